// src/bdf/detail_line_source.h — physical lines of a deck and its INCLUDEd files.
//
// Files are read whole; lines are handed out with their file name and 1-based number. A file
// pushed by INCLUDE is read to its end, then the including file resumes (MSC Nastran QRG,
// "INCLUDE": the named file's contents replace the INCLUDE statement).
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace dlmf::bdf::detail {

struct PhysLine {
  std::string_view text;  ///< without the line end
  const std::string* file = nullptr;
  int line = 0;
};

class LineSource {
 public:
  /// Starts with `text` as the main file named `name`, INCLUDEs resolved from `dir`.
  /// `key` identifies the file for the recursion check (its canonical path; empty = none).
  void PushText(std::string text, const std::string& name, const std::string& dir,
                std::string key = {});
  /// True when a file with this key is open (on the INCLUDE stack).
  bool IsOpen(const std::string& key) const;
  /// "a.bdf -> b.inc -> ..." of the open files, outermost first.
  std::string StackText() const;
  /// Next line of the innermost open file; closes finished files. False at the very end.
  bool Next(PhysLine& out);
  /// Next line of the current file only (false at its end; the file stays open).
  bool NextSameFile(PhysLine& out);
  /// The line returned last is handed out again by the next Next().
  void Unread() { unread_ = true; }
  int depth() const { return static_cast<int>(stack_.size()); }
  const std::string& current_dir() const { return stack_.back()->dir; }

 private:
  struct File {
    std::string text;
    const std::string* name = nullptr;
    std::string dir;
    std::string key;
    std::size_t pos = 0;
    int line = 0;
  };
  bool ReadLine(File& f, PhysLine& out);

  std::vector<std::unique_ptr<File>> stack_;
  std::deque<std::string> names_;  ///< stable storage for file names (RawCard points here)
  PhysLine last_;
  bool unread_ = false;
};

}  // namespace dlmf::bdf::detail
