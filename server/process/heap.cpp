#include "server/process/heap.h"

#include <malloc.h>

namespace mirsplan::server {

void release_free_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace mirsplan::server
