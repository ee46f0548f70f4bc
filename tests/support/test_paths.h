// Where the tests find their inputs.
#pragma once

#include <string>

namespace mirsplan::test {

std::string source_dir();                        // the checkout
std::string shared_dir();                        // ../shared, or $MIRSPLAN_SHARED_DIR
std::string hubmap_dir();                        // shared_dir()/anatomy/hubmap-vh-male
std::string cli_path();                          // the built `mirsplan` binary
std::string read_file(const std::string& path);  // whole file; throws if unreadable

}  // namespace mirsplan::test
