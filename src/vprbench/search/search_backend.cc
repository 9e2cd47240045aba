#include "vprbench/search/search_backend.h"

#include <cstdlib>

#include "vprbench/core/error.h"

namespace vprbench {

std::string SearchBackend::text() const {
  if (exact()) return "exact";
  std::string out = "faiss:";
  out.append(faiss_factory);
  for (const auto& [key, value] : parameters) out.append(";").append(key).append("=").append(value);
  return out;
}

SearchBackend parse_search_backend(const std::string& text) {
  SearchBackend backend;
  if (text == "exact") return backend;
  const std::string prefix = "faiss:";
  const auto fail = [&text](const std::string& why) {
    std::string message = "--search '";
    message.append(text).append("': ").append(why);
    throw Error(message);
  };
  if (text.rfind(prefix, 0) != 0) fail("expected exact or faiss:FACTORY[;nprobe=N][;efSearch=N] (docs/search.md)");
  std::string rest = text.substr(prefix.size());
  const auto semicolon = rest.find(';');
  backend.faiss_factory = rest.substr(0, semicolon);
  if (backend.faiss_factory.empty()) fail("no Faiss factory string after faiss: (e.g. faiss:IVF1024,Flat)");
  while (rest.find(';') != std::string::npos) {
    rest = rest.substr(rest.find(';') + 1);
    const std::string part = rest.substr(0, rest.find(';'));
    const auto eq = part.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == part.size())
      fail("parameter '" + part + "' is not KEY=VALUE (e.g. nprobe=16)");
    const std::string key = part.substr(0, eq), value = part.substr(eq + 1);
    char* end = nullptr;
    std::strtod(value.c_str(), &end);
    if (!end || *end != '\0') fail("parameter " + key + "=" + value + ": the value is not a number");
    for (const auto& [k, v] : backend.parameters)
      if (k == key) fail("parameter " + key + " given twice");
    backend.parameters.emplace_back(key, value);
  }
  return backend;
}

}  // namespace vprbench
