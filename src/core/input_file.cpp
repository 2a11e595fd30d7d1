// See input_file.h.
#include "core/input_file.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "core/error.h"

namespace cglab {

namespace {

[[noreturn]] void refuse_type(const std::string& path, mode_t mode) {
  throw InputError(path, 0, std::string("not a regular file (") + file_kind_name(mode) + ")");
}

[[noreturn]] void refuse_errno(const std::string& path, const char* what, int error) {
  throw InputError(path, 0, std::string(what) + ": " + std::strerror(error));
}

}  // namespace

const char* file_kind_name(unsigned mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a plain file";
}

InputFile::InputFile(std::string name, int descriptor, bool owned, std::optional<std::uint64_t> size)
    : name_(std::move(name)), descriptor_(descriptor), owned_(owned), size_(size) {}

InputFile::InputFile(InputFile&& other) noexcept
    : name_(std::move(other.name_)),
      descriptor_(std::exchange(other.descriptor_, -1)),
      owned_(std::exchange(other.owned_, false)),
      size_(other.size_) {}

InputFile& InputFile::operator=(InputFile&& other) noexcept {
  if (this != &other) {
    close();
    name_ = std::move(other.name_);
    descriptor_ = std::exchange(other.descriptor_, -1);
    owned_ = std::exchange(other.owned_, false);
    size_ = other.size_;
  }
  return *this;
}

InputFile::~InputFile() { close(); }

void InputFile::close() noexcept {
  if (owned_ && descriptor_ >= 0) ::close(descriptor_);
  descriptor_ = -1;
  owned_ = false;
}

InputFile InputFile::open(const std::string& path, Stdin stdin_mode, Links links) {
  if (path == "-" && stdin_mode == Stdin::allowed) return InputFile(kStdinName, STDIN_FILENO, false, std::nullopt);
  if (path.empty()) throw InputError("(empty path)", 0, "cannot open: No such file or directory");
  struct stat before {};
  const bool follow = links == Links::followed;
  if ((follow ? ::stat(path.c_str(), &before) : ::lstat(path.c_str(), &before)) != 0)
    refuse_errno(path, "cannot open", errno);
  if (!S_ISREG(before.st_mode)) refuse_type(path, before.st_mode);
  const int descriptor = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY | (follow ? 0 : O_NOFOLLOW));
  if (descriptor < 0) {
    if (errno == ELOOP && !follow) refuse_type(path, S_IFLNK);  // a link swapped in after lstat
    refuse_errno(path, "cannot open", errno);
  }
  InputFile file(path, descriptor, true, std::nullopt);
  struct stat after {};
  if (::fstat(descriptor, &after) != 0) refuse_errno(path, "cannot open", errno);
  if (!S_ISREG(after.st_mode)) refuse_type(path, after.st_mode);
  // Reads from a regular file never block; clearing the flag keeps them ordinary all the same.
  const int flags = ::fcntl(descriptor, F_GETFL);
  if (flags >= 0) ::fcntl(descriptor, F_SETFL, flags & ~O_NONBLOCK);
  file.size_ = static_cast<std::uint64_t>(after.st_size);
  return file;
}

std::size_t InputFile::read_some(char* buffer, std::size_t count) {
  for (;;) {
    const ssize_t n = ::read(descriptor_, buffer, count);
    if (n >= 0) return static_cast<std::size_t>(n);
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      // A non-blocking standard input (inherited that way): wait for data instead of failing.
      pollfd ready{descriptor_, POLLIN, 0};
      ::poll(&ready, 1, -1);
      continue;
    }
    if (errno != EINTR) refuse_errno(name_, "cannot read", errno);
  }
}

std::size_t InputFile::read_up_to(char* buffer, std::size_t count) {
  std::size_t total = 0;
  while (total < count) {
    const std::size_t n = read_some(buffer + total, count - total);
    if (n == 0) break;
    total += n;
  }
  return total;
}

}  // namespace cglab
