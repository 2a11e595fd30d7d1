// Opening the files cglab reads (docs/hardening.md): regular files only, so that a FIFO cannot
// hang a command and a directory or a device (/dev/urandom, /dev/zero) is named for what it is
// instead of being read as empty or endless; "-" is standard input for the readers that take a
// stream. Every failure is an InputError for the file as a whole with strerror's reason
// (`cglab: x.scene: cannot open: No such file or directory`).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace cglab {

// What a file that is not a regular one is, for "not a regular file (a FIFO)": "a directory",
// "a FIFO", "a character device", "a block device", "a socket", "a symbolic link".
const char* file_kind_name(unsigned mode);

class InputFile {
 public:
  enum class Stdin { refused, allowed };
  // Whether a symbolic link at the path is followed. The files cglab finds on its own in its
  // private folders (the SPD cache, docs/hardening.md "Files cglab opens on its own") are never
  // links: Links::refused opens them with O_NOFOLLOW and names a link as "not a regular file".
  enum class Links { followed, refused };
  // The name standard input gets in messages.
  static constexpr const char* kStdinName = "<stdin>";

  // Opens `path` for reading. A path that is not a regular file is refused before it is opened
  // ("not a regular file (a FIFO)"), and again on the open descriptor: the open itself is
  // non-blocking, so a FIFO swapped in between cannot block it, and what is read is what was
  // checked. With Stdin::allowed, "-" is standard input (whatever it is: the user chose it).
  static InputFile open(const std::string& path, Stdin stdin_mode = Stdin::refused, Links links = Links::followed);

  InputFile(InputFile&& other) noexcept;
  InputFile& operator=(InputFile&& other) noexcept;
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile();

  // The path as given, or kStdinName.
  const std::string& name() const { return name_; }
  // A regular file's size when it was opened; nullopt for standard input.
  std::optional<std::uint64_t> size() const { return size_; }
  // Reads up to `count` bytes, retrying on EINTR; returns 0 only at end of file. A read error is
  // an InputError ("cannot read: Is a directory").
  std::size_t read_some(char* buffer, std::size_t count);
  // Reads until `count` bytes or end of file; returns how many were read.
  std::size_t read_up_to(char* buffer, std::size_t count);

 private:
  InputFile(std::string name, int descriptor, bool owned, std::optional<std::uint64_t> size);
  void close() noexcept;

  std::string name_;
  int descriptor_ = -1;
  bool owned_ = false;
  std::optional<std::uint64_t> size_;
};

}  // namespace cglab
