// Physical lines of a deck and its INCLUDEd files (see detail_line_source.h).
#include "detail_line_source.h"

namespace dlmf::bdf::detail {

void LineSource::PushText(std::string text, const std::string& name, const std::string& dir,
                          std::string key) {
  names_.push_back(name);
  auto f = std::make_unique<File>();
  f->text = std::move(text);
  f->name = &names_.back();
  f->dir = dir;
  f->key = std::move(key);
  stack_.push_back(std::move(f));
}

bool LineSource::IsOpen(const std::string& key) const {
  if (key.empty()) return false;
  for (const auto& f : stack_)
    if (f->key == key) return true;
  return false;
}

std::string LineSource::StackText() const {
  std::string s;
  for (const auto& f : stack_) s += (s.empty() ? "" : " -> ") + *f->name;
  return s;
}

bool LineSource::ReadLine(File& f, PhysLine& out) {
  if (f.pos >= f.text.size()) return false;
  std::size_t end = f.text.find('\n', f.pos);
  if (end == std::string::npos) end = f.text.size();
  std::string_view line(f.text.data() + f.pos, end - f.pos);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  f.pos = end + 1;
  ++f.line;
  out = PhysLine{line, f.name, f.line};
  return true;
}

bool LineSource::Next(PhysLine& out) {
  if (unread_) {
    unread_ = false;
    out = last_;
    return true;
  }
  while (!stack_.empty()) {
    if (ReadLine(*stack_.back(), out)) {
      last_ = out;
      return true;
    }
    // Keep finished files' text alive only while their lines may still be in use: the
    // caller consumes a line before asking for the next, so the file can go now.
    stack_.pop_back();
  }
  return false;
}

bool LineSource::NextSameFile(PhysLine& out) {
  if (stack_.empty()) return false;
  if (!ReadLine(*stack_.back(), out)) return false;
  last_ = out;
  return true;
}

}  // namespace dlmf::bdf::detail
