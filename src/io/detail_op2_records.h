// src/io/detail_op2_records.h — the Fortran-record layer of the OP2 reader (dlmf/io/op2_modes.h
// describes the file layout; sources: pyNastran op2_interface/op2_reader.py, _read_record,
// read_markers, and op2_interface/utils.py reshape_bytes_block, read as documentation).
//
// The file is streamed (std::ifstream through a 1 MiB window), never loaded whole: skipped
// tables are passed record by record without reading their payloads. Every Fortran record's
// byte count is checked against the bytes left in the file and against its trailing copy
// before its payload is read, so a corrupt count can neither allocate beyond the file size nor
// read past it. Errors are InputError "path: error: OP2 [table T ]at byte N: what".
#pragma once

#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

namespace dlmf::io::detail {

using Op2Bytes = std::vector<unsigned char>;

class Op2Records {
 public:
  /// Opens `path` and detects byte order and word size from the first record (byte count 4
  /// or 8, little- or big-endian; its marker must be 3 or 2). Throws InputError otherwise.
  explicit Op2Records(const std::string& path);

  const std::string& path() const { return path_; }
  bool big_endian() const { return big_; }
  int word_bytes() const { return word_; }
  std::uint64_t file_size() const { return size_; }
  std::uint64_t pos() const { return pos_; }
  bool AtEnd() const { return pos_ >= size_; }

  /// The table named in error messages ("" = file level).
  void set_table(const std::string& name) { table_ = name; }
  [[noreturn]] void Fail(std::uint64_t offset, const std::string& what) const;

  // --- Fortran records -------------------------------------------------------------------
  /// Byte count of the Fortran record at pos() (checked against the file size and its
  /// trailing copy); pos() is unchanged.
  std::uint64_t PeekLength();
  /// Payload of the Fortran record at pos(); pos() moves past it.
  Op2Bytes ReadFortran();
  void SkipFortran();

  /// A one-word Fortran record (a marker): its value. `what` names it in the error message.
  long long ReadMarker(const char* what);
  /// The value of the marker at pos() without consuming it.
  long long PeekMarker(const char* what);
  /// Consumes markers that must have exactly these values.
  void ExpectMarkers(std::initializer_list<long long> values, const char* where);

  // --- OP2 logical records -------------------------------------------------------------
  /// A count marker n > 0, then a block of n words; further blocks while the next marker is
  /// positive (continuation). Returns all words; `offset` (if given) = where it started.
  Op2Bytes ReadRecord(std::uint64_t* offset = nullptr);
  /// Same, without keeping the data (the blocks are seeked over, their lengths checked).
  void SkipRecord();

  // --- decoding words of a record --------------------------------------------------------
  std::size_t Words(const Op2Bytes& b) const { return b.size() / static_cast<std::size_t>(word_); }
  long long Int(const Op2Bytes& b, std::size_t word) const;
  /// A real word: float32 in 32-bit files, float64 in 64-bit files.
  double Real(const Op2Bytes& b, std::size_t word) const;
  /// An 8-byte real starting at word `word` (two words in a 32-bit file, one in a 64-bit one).
  double Double(const Op2Bytes& b, std::size_t word) const;
  /// `n` words of characters from word `first`, 64-bit words de-interlaced (4 characters +
  /// 4 blanks per word → the 4 characters), trailing blanks and NULs removed.
  std::string Text(const Op2Bytes& b, std::size_t first, std::size_t n) const;

 private:
  std::uint64_t Unsigned(const unsigned char* p, int n) const;
  void ReadAt(std::uint64_t offset, unsigned char* dst, std::size_t n);
  std::uint64_t BlockWords(std::uint64_t start, long long count);  // checks one data block

  static constexpr std::size_t kWindowBytes = 1 << 20;
  std::string path_;
  std::string table_;
  std::ifstream in_;
  std::vector<unsigned char> window_;  // file bytes [window_begin_, window_begin_ + size)
  std::uint64_t window_begin_ = 0;
  std::uint64_t size_ = 0;
  std::uint64_t pos_ = 0;
  bool big_ = false;
  int word_ = 4;
};

}  // namespace dlmf::io::detail
