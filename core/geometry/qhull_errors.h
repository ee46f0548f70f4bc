// qhull reports its errors on a FILE*; this collects them in memory so the
// first "QHnnnn" line can go into an exception instead of onto stderr.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace mirsplan {

class QhullErrorCapture {
 public:
  QhullErrorCapture() : file_(open_memstream(&buffer_, &size_)) {}
  ~QhullErrorCapture() {
    if (file_) std::fclose(file_);
    std::free(buffer_);
  }
  QhullErrorCapture(const QhullErrorCapture&) = delete;
  QhullErrorCapture& operator=(const QhullErrorCapture&) = delete;

  FILE* file() const { return file_; }
  std::string first_line() {
    if (!file_) return {};
    std::fflush(file_);
    std::string text(buffer_ ? buffer_ : "", size_);
    const auto start = text.find("QH");
    if (start != std::string::npos) text = text.substr(start);
    const auto end = text.find('\n');
    return end == std::string::npos ? text : text.substr(0, end);
  }

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  FILE* file_;
};

}  // namespace mirsplan
