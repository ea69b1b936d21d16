#include "file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "ulel/protocols/protocol_error.hpp"

namespace ulel::protocols::detail {
namespace {

std::string reason(int error) { return std::strerror(error); }

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a pipe (FIFO)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string megabytes(std::size_t bytes) {
  const std::size_t mib = bytes / (1024 * 1024);
  return mib * 1024 * 1024 == bytes ? std::to_string(mib) + " MB" : std::to_string(bytes) + " bytes";
}

// protocol.file.cannot_open / cannot_read / cannot_write {path, reason}: the reason is the system's (English).
[[noreturn]] void failIo(const char* code, const std::string& path, const std::string& verb, const std::string& why) {
  throw ProtocolError(code, {{"path", path}, {"reason", why}}, "cannot " + verb + " '" + path + "': " + why);
}
[[noreturn]] void failKind(const std::string& path, mode_t mode, const char* outcome) {
  throw ProtocolError("protocol.file.not_regular", {{"path", path}, {"kind", std::string(kindOf(mode))}},
                      "'" + path + "' is " + kindOf(mode) + ", not a regular file; " + outcome);
}
[[noreturn]] void failTooLarge(const std::string& path, std::size_t limit, const std::string& size_text) {
  throw ProtocolError("protocol.file.too_large", {{"path", path}, {"limit_bytes", static_cast<std::int64_t>(limit)}},
                      "'" + path + "' is " + size_text + "larger than the limit of " + megabytes(limit) + "; refused");
}

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) noexcept : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  [[nodiscard]] int get() const noexcept { return fd_; }
  /// Closes now and reports close()'s error (it can be the first sign of a failed write).
  int close() noexcept {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc;
  }

 private:
  int fd_;
};

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

std::string readRegularFile(const std::string& path, std::size_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) failIo("protocol.file.cannot_open", path, "open", reason(errno));
  if (!S_ISREG(st.st_mode)) failKind(path, st.st_mode, "refused");
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    failTooLarge(path, max_bytes, std::to_string(st.st_size) + " bytes, ");
  // O_NONBLOCK: should the path have become a FIFO since stat(), opening it does not wait.
  FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK));
  if (fd.get() < 0) failIo("protocol.file.cannot_open", path, "open", reason(errno));
  struct stat opened {};
  if (::fstat(fd.get(), &opened) != 0 || !S_ISREG(opened.st_mode))
    throw ProtocolError("protocol.file.not_regular", {{"path", path}, {"kind", std::string("not a regular file")}},
                        "'" + path + "' is not a regular file; refused");
  std::string text;
  text.resize(max_bytes + 1);
  std::size_t used = 0;
  while (used < text.size()) {
    const ssize_t n = ::read(fd.get(), text.data() + used, text.size() - used);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) failIo("protocol.file.cannot_read", path, "read", reason(errno));
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  if (used > max_bytes) failTooLarge(path, max_bytes, "");
  text.resize(used);
  return text;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  if (path.empty() || path.back() == '/')
    throw ProtocolError("protocol.file.not_a_file_name", {{"path", path}}, "'" + path + "' does not name a file");
  mode_t mode = 0666;
  bool keep_mode = false;
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode)) failKind(path, st.st_mode, "not replaced");
    if ((st.st_mode & S_IWUSR) == 0)
      throw ProtocolError("protocol.file.read_only", {{"path", path}},
                          "'" + path + "' is read-only; not replaced (make it writable first to overwrite it)");
    mode = st.st_mode & 07777;
    keep_mode = true;
  } else if (errno != ENOENT) {
    failIo("protocol.file.cannot_write", path, "write", reason(errno));
  }

  const std::string dir = directoryOf(path);
  static std::atomic<unsigned> counter{0};
  const std::string tmp =
      dir + "/." + baseName(path) + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
  FileDescriptor fd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, mode));
  if (fd.get() < 0) failIo("protocol.file.cannot_write", path, "write", reason(errno));
  auto fail = [&](const std::string& what, int error) {
    ::unlink(tmp.c_str());
    failIo("protocol.file.cannot_write", path, "write", what + ": " + reason(error));
  };
  // The umask does not apply to fchmod: an existing target's bits are kept exactly.
  if (keep_mode && ::fchmod(fd.get(), mode) != 0) fail("setting its permissions", errno);
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd.get(), content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("writing", errno);
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd.get()) != 0) fail("flushing to disk", errno);
  if (fd.close() != 0) fail("closing", errno);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("replacing it", errno);
  FileDescriptor dfd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dfd.get() >= 0) (void)::fsync(dfd.get());  // the rename itself durable; best effort
}

}  // namespace ulel::protocols::detail
