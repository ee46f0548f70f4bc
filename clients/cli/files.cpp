#include "clients/cli/files.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace mirsplan::cli {

api::json read_json_file(const std::string& path) {
  return api::parse_json_text(read_text_file(path));
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw api::ValidationError({{"", "cannot read file '" + path + "'"}});
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + path + "'");
    out << text;
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw std::runtime_error("cannot write '" + path + "'");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write '" + path + "'");
  }
}

void emit_document(const std::string& path, const api::json& doc) { emit_text(path, doc.dump(1)); }

void emit_text(const std::string& path, std::string text) {
  text += '\n';
  if (path.empty()) {
    std::cout << text << std::flush;
  } else {
    write_file_atomically(path, text);
  }
}

void print_validation_errors(const std::string& what, const api::ValidationError& e) {
  std::cerr << "mirsplan: " << what << " is invalid:\n";
  for (const auto& error : e.errors())
    std::cerr << "  " << (error.pointer.empty() ? "(document)" : error.pointer) << ": "
              << error.message << "\n";
}

}  // namespace mirsplan::cli
