// Implementation of dlmf/common/gnuplot.h (popen of the system's gnuplot, pictures staged).
#include "dlmf/common/gnuplot.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "dlmf/common/atomic_file.h"
#include "dlmf/common/error.h"

namespace dlmf {

namespace fs = std::filesystem;

bool GnuplotAvailable() {
  return std::system("command -v gnuplot > /dev/null 2>&1") == 0;
}

std::string GnuplotQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "''";
    else out += c;
  }
  return out + "'";
}

namespace {

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

/// The string of a gnuplot quoted literal starting at line[i] ('…' with '' for a quote, or
/// "…" with backslash escapes); false when there is none. *end is one past the closing quote.
bool ParseQuoted(const std::string& line, std::size_t i, std::string* value, std::size_t* end) {
  if (i >= line.size() || (line[i] != '\'' && line[i] != '"')) return false;
  const char q = line[i++];
  std::string v;
  while (i < line.size()) {
    const char c = line[i];
    if (q == '\'' && c == '\'') {
      if (i + 1 < line.size() && line[i + 1] == '\'') {
        v += '\'';
        i += 2;
        continue;
      }
      *value = v;
      *end = i + 1;
      return true;
    }
    if (q == '"' && c == '\\' && i + 1 < line.size()) {
      v += line[i + 1];
      i += 2;
      continue;
    }
    if (q == '"' && c == '"') {
      *value = v;
      *end = i + 1;
      return true;
    }
    v += c;
    ++i;
  }
  return false;
}

/// When `line` is `[spaces]<keyword>[spaces]<quoted>…` (keyword = "set output", also the
/// abbreviations "set out", "set o"… are not used by the project and not recognised), the
/// quoted text and where it starts/ends.
bool MatchCommand(const std::string& line, const std::vector<std::string>& words,
                  std::string* value, std::size_t* begin, std::size_t* end) {
  std::size_t i = 0;
  for (const std::string& w : words) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (line.compare(i, w.size(), w) != 0) return false;
    i += w.size();
    if (i < line.size() && line[i] != ' ' && line[i] != '\t') return false;
  }
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  *begin = i;
  return ParseQuoted(line, i, value, end);
}

struct Staged {
  fs::path final_path;
  fs::path staged_path;
};

/// Staging folders made for one RunGnuplot call, removed with everything in them on exit.
struct StagingFolders {
  std::map<fs::path, fs::path> by_parent;  ///< final folder -> its staging folder
  ~StagingFolders() {
    for (const auto& [parent, staging] : by_parent) {
      std::error_code ec;
      fs::remove_all(staging, ec);
    }
  }
  fs::path For(const fs::path& parent, const std::string& script_path) {
    auto it = by_parent.find(parent);
    if (it != by_parent.end()) return it->second;
    const fs::path dir = TemporaryPath(parent.string(), "");
    std::error_code ec;
    fs::create_directory(dir, ec);
    if (ec)
      throw InputError(script_path + ": error: cannot make the staging folder " + dir.string() +
                       " for the pictures: " + ec.message());
    by_parent.emplace(parent, dir);
    return dir;
  }
};

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  if (from.empty()) return s;
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

}  // namespace

std::vector<std::string> RunGnuplot(const std::string& script_path, const std::string& executable) {
  if (executable == "gnuplot" && !GnuplotAvailable())
    throw InputError(script_path +
                     ": error: gnuplot is not installed; install it (apt-get install gnuplot-nox) "
                     "or run the script later: the data and script are kept");
  const fs::path script = fs::absolute(script_path);
  const fs::path script_dir = script.parent_path();
  std::ifstream in(script, std::ios::binary);
  if (!in) throw InputError(script_path + ": error: cannot read the gnuplot script");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();

  // The copy with every quoted output staged; line count and order unchanged.
  StagingFolders staging;
  std::vector<Staged> pictures;
  std::map<fs::path, std::size_t> seen;
  fs::path cwd = script_dir;
  std::string copy;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    const bool has_nl = nl != std::string::npos;
    if (!has_nl) nl = text.size();
    std::string line = text.substr(pos, nl - pos);
    pos = has_nl ? nl + 1 : nl;
    std::string value;
    std::size_t b = 0, e = 0;
    if (MatchCommand(line, {"cd"}, &value, &b, &e)) {
      const fs::path d(value);
      cwd = d.is_absolute() ? d : (cwd / d);
    } else if (MatchCommand(line, {"set", "output"}, &value, &b, &e) && !value.empty()) {
      const fs::path v(value);
      const fs::path final_path = (v.is_absolute() ? v : cwd / v).lexically_normal();
      const fs::path dir = staging.For(final_path.parent_path(), script_path);
      const fs::path staged = dir / final_path.filename();
      if (seen.emplace(final_path, pictures.size()).second) pictures.push_back({final_path, staged});
      line = line.substr(0, b) + GnuplotQuote(staged.string()) + line.substr(e);
    }
    copy += line;
    if (has_nl) copy += '\n';
  }
  const fs::path own_dir = staging.For(script_dir, script_path);
  const fs::path copy_path = own_dir / script.filename();
  {
    std::ofstream out(copy_path, std::ios::binary | std::ios::trunc);
    out << copy;
    out.close();
    if (!out) throw InputError(script_path + ": error: cannot write the staged copy of the script");
  }

  const std::string cmd = "cd " + ShellQuote(script_dir.string()) + " && " +
                          ShellQuote(executable) + " " + ShellQuote(copy_path.string()) + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) throw InputError(script_path + ": error: cannot start gnuplot");
  std::string output;
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) output += buf.data();
  const int status = ::pclose(pipe);
  output = Replace(output, copy_path.string(), script.string());
  if (status != 0 || output.find("error") != std::string::npos)
    throw InputError(script_path + ": error: gnuplot failed:\n" + output);
  for (const Staged& p : pictures) {
    std::error_code ec;
    const auto size = fs::file_size(p.staged_path, ec);
    if (ec || size == 0)
      throw InputError(script_path + ": error: gnuplot made no picture " + p.final_path.string() +
                       (output.empty() ? std::string() : ":\n" + output));
  }
  std::vector<std::string> written;
  for (const Staged& p : pictures) {
    std::error_code ec;
    fs::rename(p.staged_path, p.final_path, ec);
    if (ec)
      throw InputError(p.final_path.string() + ": error: cannot move the picture into place: " +
                       ec.message());
    written.push_back(p.final_path.string());
  }
  return written;
}

}  // namespace dlmf
