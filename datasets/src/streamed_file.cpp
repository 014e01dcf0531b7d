#include "roughsphere/datasets/streamed_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "roughsphere/datasets/data_error.hpp"

namespace roughsphere::datasets {

StreamedFile::StreamedFile(const std::filesystem::path& file, std::string target) : target_(std::move(target)) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0666);
  if (fd_ < 0) throw DataError(target_, 0, std::string("cannot write: ") + std::strerror(errno));
}

StreamedFile::~StreamedFile() {
  if (fd_ >= 0) ::close(fd_);
}

void StreamedFile::write(std::string_view bytes) {
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      throw DataError(target_, 0, std::string("cannot write: ") + std::strerror(err) + " (nothing replaced)");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void StreamedFile::close() {
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0 && errno != EINTR)
    throw DataError(target_, 0, std::string("cannot write: ") + std::strerror(errno) + " (nothing replaced)");
}

}  // namespace roughsphere::datasets
