#include "server/store/ids.h"

#include <mutex>
#include <random>

namespace mirsplan::server {

std::string random_id(const std::string& prefix) {
  static std::mutex mutex;
  static std::random_device device;  // /dev/urandom on Linux
  static const char kHex[] = "0123456789abcdef";
  std::string id = prefix;
  std::lock_guard lock(mutex);
  for (int i = 0; i < 4; ++i) {
    const unsigned int word = device();
    for (int k = 0; k < 8; ++k) id += kHex[(word >> (4 * k)) & 15];
  }
  return id;
}

}  // namespace mirsplan::server
