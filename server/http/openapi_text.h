// The OpenAPI document (api/openapi.yaml), embedded at build time.
#pragma once

namespace mirsplan::server {

const char* openapi_text();

}  // namespace mirsplan::server
