// Plans take whole cores for seconds at a time; the HTTP threads answer in
// microseconds. On a machine with as many cores as plan workers (the
// default), a request that arrives while every worker plans waits for the
// scheduler to give it a core. A worker therefore runs at a lower CPU
// priority than the threads that serve requests, so that GET, the event
// streams and the accept loop go first and planning takes the rest.
#pragma once

namespace mirsplan::server {

// Lowers the calling thread's priority by kWorkerNiceness (Linux: nice is per
// thread); once per thread, later calls do nothing. Failure is harmless: the
// thread keeps its priority.
void lower_worker_priority();

constexpr int kWorkerNiceness = 10;

}  // namespace mirsplan::server
