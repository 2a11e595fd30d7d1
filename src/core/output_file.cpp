// The output writer (see output_file.h).
#include "core/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/error.h"
#include "core/temporary_files.h"

namespace cglab {

namespace {

// Symlink chains longer than this are refused, as the kernel refuses them (ELOOP).
constexpr int kMaxSymlinkHops = 40;

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw Error(path + ": cannot write: " + why);
}
[[noreturn]] void refuse_errno(const std::string& path, const std::string& what, int error_number) {
  refuse(path, what + std::strerror(error_number));
}

std::string folder_of(const std::string& file) {
  const std::string parent = std::filesystem::path(file).parent_path().string();
  return parent.empty() ? "." : parent;
}

// The file the bytes of `path` go to, and what it is now.
struct Target {
  std::string file;  // symlinks followed; absolute only where realpath made it so
  bool exists = false;
  bool in_place = false;  // exists and is neither a regular file nor a directory
  struct stat info {};
};

void check_folder(const std::string& path, const std::string& file) {
  const std::string folder = folder_of(file);
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0) {
    if (errno == ENOENT) refuse(path, "the folder '" + folder + "' does not exist");
    refuse_errno(path, "the folder '" + folder + "': ", errno);
  }
  if (!S_ISDIR(info.st_mode)) refuse(path, "'" + folder + "' is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    refuse_errno(path, "the folder '" + folder + "' is not writable: ", errno);
}

Target resolve(const std::string& path) {
  if (path.empty()) throw Error("an output path is empty");
  Target target;
  if (::stat(path.c_str(), &target.info) == 0) {
    target.exists = true;
    if (S_ISDIR(target.info.st_mode)) refuse(path, "it is a directory");
    if (!S_ISREG(target.info.st_mode)) {
      // A device or FIFO: written where it is, through any links, by open().
      if (::access(path.c_str(), W_OK) != 0) refuse_errno(path, "", errno);
      target.file = path;
      target.in_place = true;
      return target;
    }
    char real[PATH_MAX];
    if (!::realpath(path.c_str(), real)) refuse_errno(path, "", errno);
    target.file = real;
    check_folder(path, target.file);
    return target;
  }
  if (errno != ENOENT) refuse_errno(path, "", errno);
  // Missing — or a (chain of) symlink(s) to a missing name: that name is the file to create, so
  // that the link keeps pointing at the output.
  std::string file = path;
  for (int hops = 0;; ++hops) {
    struct stat link {};
    if (::lstat(file.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) break;
    if (hops == kMaxSymlinkHops) refuse_errno(path, "", ELOOP);
    char buffer[PATH_MAX];
    const ssize_t n = ::readlink(file.c_str(), buffer, sizeof buffer - 1);
    if (n < 0) refuse_errno(path, "", errno);
    const std::string next(buffer, static_cast<std::size_t>(n));
    file = next.front() == '/' ? next : folder_of(file) + "/" + next;
  }
  target.file = file;
  check_folder(path, target.file);
  return target;
}

// The one identity two output paths must not share: the canonical name, with the existing file's
// device and inode (a hard link has another name).
struct Identity {
  std::string canonical;
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
  bool same_as(const Identity& other) const {
    return canonical == other.canonical || (exists && other.exists && device == other.device && inode == other.inode);
  }
};

Identity identity_of(const Target& target) {
  Identity id;
  std::error_code ignored;
  id.canonical = std::filesystem::weakly_canonical(target.file, ignored).string();
  if (id.canonical.empty()) id.canonical = std::filesystem::absolute(target.file, ignored).lexically_normal().string();
  id.exists = target.exists;
  id.device = target.info.st_dev;
  id.inode = target.info.st_ino;
  return id;
}

void write_all(int fd, std::string_view bytes, const std::string& path) {
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(path + ": write failed: " + std::strerror(errno));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void write_in_place(const std::string& path, const std::string& file, std::string_view bytes) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw Error(path + ": cannot open: " + std::strerror(errno));
  try {
    write_all(fd, bytes, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw Error(path + ": close failed: " + std::strerror(errno));
}

mode_t new_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

// An own file (write_own_file) must be a regular file or missing, looked at with or without
// following links.
void check_own_file(const std::string& path, InputFile::Links links) {
  struct stat info {};
  const bool follow = links == InputFile::Links::followed;
  if ((follow ? ::stat(path.c_str(), &info) : ::lstat(path.c_str(), &info)) == 0) {
    if (!S_ISREG(info.st_mode)) refuse(path, std::string("not a regular file (") + file_kind_name(info.st_mode) + ")");
  } else if (errno != ENOENT) {
    refuse_errno(path, "", errno);
  }
}

}  // namespace

void check_output_path(const std::string& path) { resolve(path); }

OutputFiles::~OutputFiles() { discard_temporaries(); }

OutputFiles::Id OutputFiles::add(const std::string& path) {
  const Target target = resolve(path);
  const Identity identity = identity_of(target);
  for (const Output& other : outputs_)
    if (identity_of(resolve(other.path)).same_as(identity))
      throw Error(path + ": cannot write: it is the same file as the output " + other.path);
  Output output;
  output.path = path;
  outputs_.push_back(std::move(output));
  return outputs_.size() - 1;
}

OutputFiles::Id OutputFiles::add_own_file(const std::string& path, InputFile::Links links) {
  check_own_file(path, links);
  const Id id = add(path);
  outputs_[id].own_file = true;
  outputs_[id].links = links;
  return id;
}

void OutputFiles::stage(Id id, std::string_view contents) {
  Output& output = outputs_.at(id);
  if (output.staged) throw std::logic_error("output staged twice: " + output.path);
  // Minutes may have passed since add(): look again.
  if (output.own_file) check_own_file(output.path, output.links);
  const Target target = resolve(output.path);
  if (output.own_file && target.in_place) refuse(output.path, "not a regular file");
  output.target = target.file;
  if (target.in_place) {
    output.in_place = true;
    output.pending.assign(contents);
    output.staged = true;
    return;
  }
  std::string pattern = target.file + ".tmp-XXXXXX";
  int fd = -1;
  {
    const TerminationSignalsBlocked blocked;  // no signal between creating and registering
    fd = ::mkstemp(pattern.data());
    if (fd < 0) throw Error(output.path + ": cannot create a temporary file beside it: " + std::strerror(errno));
    output.temporary = pattern;
    output.slot = register_temporary(output.temporary);
  }
  auto fail = [&](const std::string& what, int error_number) {
    ::close(fd);
    discard_temporaries();
    throw Error(output.path + ": " + what + ": " + std::strerror(error_number));
  };
  try {
    write_all(fd, contents, output.path);
  } catch (const Error&) {
    ::close(fd);
    discard_temporaries();
    throw;
  }
  // mkstemp makes 0600 files: give the output the mode (and owner) of the file it replaces, or a
  // new file's usual mode.
  if (::fchmod(fd, target.exists ? (target.info.st_mode & 07777) : new_file_mode()) != 0)
    fail("cannot set the file mode", errno);
  if (target.exists && (target.info.st_uid != ::geteuid() || target.info.st_gid != ::getegid())) {
    if (::fchown(fd, target.info.st_uid, target.info.st_gid) != 0) {
      // Not ours to give away (not root): the new file is the writer's, like any file it creates.
    }
    // fchown may clear set-id bits; put the mode back.
    if (::fchmod(fd, target.info.st_mode & 07777) != 0) fail("cannot set the file mode", errno);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) fail("fsync failed", errno);
  if (::close(fd) != 0) {
    const int saved = errno;
    discard_temporaries();
    throw Error(output.path + ": close failed: " + std::strerror(saved));
  }
  output.staged = true;
}

void OutputFiles::commit() {
  for (const Output& output : outputs_)
    if (!output.staged) throw std::logic_error("output never produced: " + output.path);
  // Devices and FIFOs first: they cannot be undone, so they go while nothing else has changed.
  for (Output& output : outputs_)
    if (output.in_place) {
      write_in_place(output.path, output.target, output.pending);
      output.pending = std::string();
    }
  const TerminationSignalsBlocked blocked;  // every rename, then the signal
  for (Output& output : outputs_) {
    if (output.in_place) continue;
    if (::rename(output.temporary.c_str(), output.target.c_str()) != 0)
      throw Error(output.path + ": cannot rename the temporary file into place: " + std::strerror(errno));
    unregister_temporary(output.slot);
    output.slot = -1;
    output.temporary.clear();
  }
}

void OutputFiles::discard_temporaries() noexcept {
  for (Output& output : outputs_) {
    if (output.temporary.empty()) continue;
    ::unlink(output.temporary.c_str());
    unregister_temporary(output.slot);
    output.slot = -1;
    output.temporary.clear();
  }
}

AppendingOutput::AppendingOutput(const std::string& path) : path_(path) {
  const Target target = resolve(path);
  // The resolved file, so that a dangling symlink's target is created where the link points.
  fd_ = ::open(target.file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOCTTY | O_CLOEXEC, 0666);
  if (fd_ < 0) throw Error(path + ": cannot open: " + std::strerror(errno));
}

AppendingOutput::~AppendingOutput() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendingOutput::append(std::string_view bytes) { write_all(fd_, bytes, path_); }

void write_output_file(const std::string& path, std::string_view contents) {
  const Target target = resolve(path);
  if (target.in_place) {
    // A set of one needs no holding back: write it now, without a copy of the bytes.
    write_in_place(path, target.file, contents);
    return;
  }
  OutputFiles outputs;
  outputs.stage(outputs.add(path), contents);
  outputs.commit();
}

void write_own_file(const std::string& path, std::string_view contents, InputFile::Links links) {
  OutputFiles outputs;
  outputs.stage(outputs.add_own_file(path, links), contents);
  outputs.commit();
}

}  // namespace cglab
