#include "server/http/header_text.h"

#include <cctype>

namespace mirsplan::server {

std::vector<std::string> comma_list(std::string_view text) {
  std::vector<std::string> pieces;
  std::size_t from = 0;
  while (true) {
    const std::size_t comma = text.find(',', from);
    pieces.emplace_back(text.substr(from, comma == std::string_view::npos ? comma : comma - from));
    if (comma == std::string_view::npos) return pieces;
    from = comma + 1;
  }
}

std::string trimmed(std::string_view text) {
  const auto begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string_view::npos) return {};
  const auto end = text.find_last_not_of(" \t\r\n");
  return std::string(text.substr(begin, end - begin + 1));
}

std::string squeezed_lower(std::string_view text) {
  std::string out;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace mirsplan::server
