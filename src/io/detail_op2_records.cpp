// Implementation of src/io/detail_op2_records.h.
#include "detail_op2_records.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstring>

#include "detail_text.h"
#include "dlmf/common/error.h"

namespace dlmf::io::detail {

Op2Records::Op2Records(const std::string& path) : path_(path) {
  in_.open(path, std::ios::binary);
  if (!in_) ThrowAt(path, 0, "cannot open the OP2 file for reading");
  in_.seekg(0, std::ios::end);
  const std::streamoff end = in_.tellg();
  if (end < 0) ThrowAt(path, 0, "cannot determine the size of the OP2 file");
  size_ = static_cast<std::uint64_t>(end);
  if (size_ < 12)
    Fail(0, fmt::format("the file has {} bytes; an OP2 file starts with a 12-byte marker record", size_));
  unsigned char b[4];
  ReadAt(0, b, 4);
  const std::uint32_t le = b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
  const std::uint32_t be = b[3] | (b[2] << 8) | (b[1] << 16) | (static_cast<std::uint32_t>(b[0]) << 24);
  if (le == 4 || le == 8) {
    big_ = false;
    word_ = static_cast<int>(le);
  } else if (be == 4 || be == 8) {
    big_ = true;
    word_ = static_cast<int>(be);
  } else {
    Fail(0, fmt::format("not an OP2 file: the first record's byte count reads {} (little-endian) "
                        "or {} (big-endian); expected 4 (32-bit words) or 8 (64-bit words)",
                        le, be));
  }
  const long long first = PeekMarker("first marker");
  if (first != 3 && first != 2)
    Fail(0, fmt::format("not an OP2 file: the first marker is {}; expected 3 (header record) or "
                        "2 (a table name, PARAM POST -2 files)", first));
}

void Op2Records::Fail(std::uint64_t offset, const std::string& what) const {
  const std::string where = table_.empty() ? std::string("OP2") : "OP2 table " + table_;
  ThrowAt(path_, 0, fmt::format("{} at byte {}: {}", where, offset, what));
}

void Op2Records::ReadAt(std::uint64_t offset, unsigned char* dst, std::size_t n) {
  if (offset > size_ || n > size_ - offset)
    Fail(offset, fmt::format("the file ends after {} bytes, inside a record", size_));
  if (n == 0) return;
  // Small reads (counts, markers, short records) go through a window of the file, so a table
  // of many short records costs a few system calls, not several per record.
  if (offset < window_begin_ || offset + n > window_begin_ + window_.size()) {
    if (n > kWindowBytes) {
      in_.clear();
      in_.seekg(static_cast<std::streamoff>(offset));
      in_.read(reinterpret_cast<char*>(dst), static_cast<std::streamsize>(n));
      if (!in_ || static_cast<std::size_t>(in_.gcount()) != n) Fail(offset, "read error");
      return;
    }
    window_begin_ = offset;
    window_.resize(static_cast<std::size_t>(std::min<std::uint64_t>(kWindowBytes, size_ - offset)));
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(offset));
    in_.read(reinterpret_cast<char*>(window_.data()), static_cast<std::streamsize>(window_.size()));
    if (!in_ || static_cast<std::size_t>(in_.gcount()) != window_.size()) Fail(offset, "read error");
  }
  std::memcpy(dst, window_.data() + (offset - window_begin_), n);
}

std::uint64_t Op2Records::Unsigned(const unsigned char* p, int n) const {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | p[big_ ? i : n - 1 - i];
  return v;
}

std::uint64_t Op2Records::PeekLength() {
  if (pos_ >= size_) Fail(pos_, "the file ends where a record was expected");
  if (size_ - pos_ < 8)
    Fail(pos_, fmt::format("the file ends after {} bytes, inside a record's byte count", size_));
  unsigned char b[4];
  ReadAt(pos_, b, 4);
  const auto n = static_cast<std::int32_t>(static_cast<std::uint32_t>(Unsigned(b, 4)));
  if (n < 0) Fail(pos_, fmt::format("record byte count {} is negative", n));
  const auto len = static_cast<std::uint64_t>(n);
  if (len > size_ - pos_ - 8)
    Fail(pos_, fmt::format("record of {} bytes runs past the end of the file ({} bytes)", len, size_));
  ReadAt(pos_ + 4 + len, b, 4);
  const auto tail = static_cast<std::int32_t>(static_cast<std::uint32_t>(Unsigned(b, 4)));
  if (tail != n)
    Fail(pos_, fmt::format("record byte count {} is followed by a trailing count {}; the two "
                           "must be equal (corrupt or truncated file)", n, tail));
  return len;
}

Op2Bytes Op2Records::ReadFortran() {
  const std::uint64_t len = PeekLength();
  Op2Bytes out(static_cast<std::size_t>(len));
  if (len > 0) ReadAt(pos_ + 4, out.data(), out.size());
  pos_ += 8 + len;
  return out;
}

void Op2Records::SkipFortran() { pos_ += 8 + PeekLength(); }

long long Op2Records::PeekMarker(const char* what) {
  if (pos_ >= size_)
    Fail(pos_, fmt::format("the file ends where a marker ({}) was expected: the OP2 was not closed "
                           "(did Nastran stop early? see its F06)", what));
  const std::uint64_t len = PeekLength();
  if (len != static_cast<std::uint64_t>(word_))
    Fail(pos_, fmt::format("expected a marker ({}: a record of one {}-byte word), found a record "
                           "of {} bytes", what, word_, len));
  unsigned char b[8];
  ReadAt(pos_ + 4, b, static_cast<std::size_t>(word_));
  const std::uint64_t u = Unsigned(b, word_);
  return word_ == 4 ? static_cast<long long>(static_cast<std::int32_t>(static_cast<std::uint32_t>(u)))
                    : static_cast<long long>(static_cast<std::int64_t>(u));
}

long long Op2Records::ReadMarker(const char* what) {
  const long long v = PeekMarker(what);
  pos_ += 8 + static_cast<std::uint64_t>(word_);
  return v;
}

void Op2Records::ExpectMarkers(std::initializer_list<long long> values, const char* where) {
  for (const long long v : values) {
    const std::uint64_t at = pos_;
    const long long got = ReadMarker(where);
    if (got != v) {
      std::string seq;
      for (const long long x : values) seq += (seq.empty() ? "" : ", ") + std::to_string(x);
      Fail(at, fmt::format("{}: expected the markers [{}], found {} in place of {}", where, seq, got, v));
    }
  }
}

// Checks the data block that follows a count marker `count` read at `start`; returns its
// byte length.
std::uint64_t Op2Records::BlockWords(std::uint64_t start, long long count) {
  if (count <= 0)
    Fail(start, fmt::format("expected a data record (a positive word count), found the marker {}", count));
  const std::uint64_t len = PeekLength();
  const auto words = static_cast<std::uint64_t>(count);
  if (words > size_ || len != words * static_cast<std::uint64_t>(word_))
    Fail(pos_, fmt::format("the word count {} announces {} bytes, the record that follows has {}", count,
                           words > size_ ? std::string("more than the file's") : std::to_string(words * static_cast<std::uint64_t>(word_)),
                           len));
  return len;
}

Op2Bytes Op2Records::ReadRecord(std::uint64_t* offset) {
  if (offset) *offset = pos_;
  Op2Bytes out;
  bool first = true;
  while (first || (!AtEnd() && PeekMarker("record continuation or next marker") > 0)) {
    const std::uint64_t start = pos_;
    const long long count = ReadMarker("record word count");
    BlockWords(start, count);
    Op2Bytes block = ReadFortran();
    if (first) out = std::move(block);
    else out.insert(out.end(), block.begin(), block.end());
    first = false;
  }
  return out;
}

void Op2Records::SkipRecord() {
  bool first = true;
  while (first || (!AtEnd() && PeekMarker("record continuation or next marker") > 0)) {
    const std::uint64_t start = pos_;
    const long long count = ReadMarker("record word count");
    pos_ += 8 + BlockWords(start, count);
    first = false;
  }
}

long long Op2Records::Int(const Op2Bytes& b, std::size_t word) const {
  const std::size_t at = word * static_cast<std::size_t>(word_);
  DLMF_ASSERT(at + static_cast<std::size_t>(word_) <= b.size(), "OP2 word index past the record");
  const std::uint64_t u = Unsigned(b.data() + at, word_);
  return word_ == 4 ? static_cast<long long>(static_cast<std::int32_t>(static_cast<std::uint32_t>(u)))
                    : static_cast<long long>(static_cast<std::int64_t>(u));
}

double Op2Records::Real(const Op2Bytes& b, std::size_t word) const {
  const std::size_t at = word * static_cast<std::size_t>(word_);
  DLMF_ASSERT(at + static_cast<std::size_t>(word_) <= b.size(), "OP2 word index past the record");
  const std::uint64_t u = Unsigned(b.data() + at, word_);
  return word_ == 4 ? static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(u)))
                    : std::bit_cast<double>(u);
}

double Op2Records::Double(const Op2Bytes& b, std::size_t word) const {
  const std::size_t at = word * static_cast<std::size_t>(word_);
  DLMF_ASSERT(at + 8 <= b.size(), "OP2 word index past the record");
  return std::bit_cast<double>(Unsigned(b.data() + at, 8));
}

std::string Op2Records::Text(const Op2Bytes& b, std::size_t first, std::size_t n) const {
  const auto w = static_cast<std::size_t>(word_);
  DLMF_ASSERT((first + n) * w <= b.size(), "OP2 text past the record");
  const unsigned char* p = b.data() + first * w;
  std::string s;
  if (w == 4) {
    s.assign(reinterpret_cast<const char*>(p), 4 * n);
  } else {
    bool interlaced = true;  // Simcenter: 4 characters + 4 blanks per 8-byte word
    for (std::size_t i = 0; i < n && interlaced; ++i)
      for (std::size_t k = 4; k < 8; ++k)
        if (p[8 * i + k] != ' ' && p[8 * i + k] != 0) interlaced = false;
    if (interlaced) {
      for (std::size_t i = 0; i < n; ++i) s.append(reinterpret_cast<const char*>(p + 8 * i), 4);
    } else {
      s.assign(reinterpret_cast<const char*>(p), 4 * n);  // MSC: the characters, then blanks
    }
  }
  for (char& c : s)
    if (c != 0 && (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126)) c = '?';
  while (!s.empty() && (s.back() == ' ' || s.back() == 0)) s.pop_back();
  for (char& c : s)
    if (c == 0) c = ' ';
  return s;
}

}  // namespace dlmf::io::detail
