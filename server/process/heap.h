// Giving freed memory back to the system. glibc keeps what a request freed in
// the allocating thread's arena, and the HTTP threads each get one: after a
// few scene uploads on different threads the process would hold every
// arena's high-water mark (measured: 292 MiB resident for a 48 MiB cache
// after twelve 200,000-point uploads). Trimming after the requests that
// build scenes keeps the process at the scene cache plus one build's work.
#pragma once

namespace mirsplan::server {

// Returns the free pages of every arena to the system (malloc_trim); a few
// milliseconds for a few hundred MiB of heap.
void release_free_memory();

}  // namespace mirsplan::server
