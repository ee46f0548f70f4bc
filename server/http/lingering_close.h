// Ending a connection whose request body was left unread (over the size
// limit, or unreadable). cpp-httplib 0.11 answers such a request and then
// parses the unread rest of the body as the next requests on the connection
// (soak finding F3): bytes inside a body become requests nobody sent, which
// is how request smuggling starts. A connection the handler abandons is
// therefore closed after its answer, the way nginx's lingering_close does
// it: send the answer, half-close (FIN), read and discard what the client
// still sends for a bounded time so the close does not reset the connection
// before the client has read the answer, then end it.
#pragma once

// clang-format off
#include <httplib.h>
// clang-format on

namespace mirsplan::server {

// Marks the connection of the request this thread is handling: it ends
// after the answer.
void abandon_connection();

// Called once the answer to `req` is written: for an abandoned connection,
// the half-close and the bounded drain described above, after which
// httplib's next read on it sees its end. Returns whether it was abandoned.
bool end_abandoned_connection(const httplib::Request& req);

}  // namespace mirsplan::server
