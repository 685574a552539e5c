#include "common/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace sgv::exporters {

namespace {

bool g_fsync_each_file = true;

std::string temp_path_for(const std::string& path) {
  std::filesystem::path p(path);
  std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  return (dir / ("." + p.filename().string() + ".sgv-tmp-XXXXXX")).string();
}

// Writes the pieces to a fresh temporary next to `path` (writev(2), a batch of pieces per call); returns the
// temporary's name.
std::string write_temp(const std::string& path, const std::vector<std::span<const std::uint8_t>>& pieces) {
  std::filesystem::path p(path);
  if (p.filename().empty()) throw std::runtime_error("cannot write '" + path + "': not a file name");
  std::string tmpl = temp_path_for(path);
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  int fd = ::mkstemp(name.data());
  if (fd < 0) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  std::string tmp(name.data());
  ::fchmod(fd, 0644);
  // At most 1 MiB per call: a 10^7-atom supercell's 245 MB in calls of 100 MB or more took 3-5x the kernel
  // time of 1 MiB calls (copying into the page cache; docs/performance.md).
  constexpr std::size_t kCallBytes = std::size_t(1) << 20;
  std::vector<iovec> iov;
  for (const auto& piece : pieces)
    for (std::size_t at = 0; at < piece.size(); at += kCallBytes)
      iov.push_back({const_cast<std::uint8_t*>(piece.data()) + at, std::min(kCallBytes, piece.size() - at)});
  std::size_t next = 0;  // first iovec not fully written
  while (next < iov.size()) {
    int batch = 0;  // iovecs of at most kCallBytes together (at least one), at most IOV_MAX
    for (std::size_t bytes = 0; next + batch < iov.size() && batch < 1024; ++batch) {
      bytes += iov[next + batch].iov_len;
      if (batch > 0 && bytes > kCallBytes) break;
    }
    ssize_t n = ::writev(fd, iov.data() + next, batch);
    if (n <= 0) {
      if (n < 0 && errno == EINTR) continue;
      int err = n < 0 ? errno : EIO;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error("cannot write '" + path + "': " + std::strerror(err));
    }
    auto left = static_cast<std::size_t>(n);  // skip what was written, maybe ending inside a piece
    while (next < iov.size() && left >= iov[next].iov_len) left -= iov[next++].iov_len;
    if (left > 0) {
      iov[next].iov_base = static_cast<std::uint8_t*>(iov[next].iov_base) + left;
      iov[next].iov_len -= left;
    }
  }
  if ((g_fsync_each_file && ::fsync(fd) != 0) || ::close(fd) != 0) {
    int err = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(err));
  }
  return tmp;
}

}  // namespace

void set_fsync_each_file(bool on) {
  g_fsync_each_file = on;
}

void write_files_atomically(const std::vector<OutputFile>& files) {
  // rename(2) onto a directory fails only after earlier files were renamed: refuse before touching any.
  for (const auto& f : files) {
    struct stat st;
    if (::stat(f.path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      throw std::runtime_error("cannot write '" + f.path + "': is a directory");
  }
  std::vector<std::string> temps;
  try {
    for (const auto& f : files) temps.push_back(write_temp(f.path, f.pieces));
  } catch (...) {
    for (const auto& t : temps) ::unlink(t.c_str());
    throw;
  }
  for (size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temps[i].c_str(), files[i].path.c_str()) != 0) {
      int err = errno;
      for (size_t j = i; j < temps.size(); ++j) ::unlink(temps[j].c_str());
      throw std::runtime_error("cannot write '" + files[i].path + "': " + std::strerror(err));
    }
  }
}

void write_file_atomically(const std::string& path, std::span<const std::uint8_t> bytes) {
  write_files_atomically({OutputFile{path, {bytes}}});
}

void write_file_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(
      path, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace sgv::exporters
