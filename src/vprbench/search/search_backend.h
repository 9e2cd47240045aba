#pragma once
// Which search finds each query's best refs (docs/search.md): the exact streamed search (our kernels, every
// rank known), or a Faiss index built from a factory string, which returns the top K only.
#include <string>
#include <utility>
#include <vector>

namespace vprbench {

struct SearchBackend {
  // Empty: exact. Otherwise a Faiss index_factory string ("Flat", "IVF4096,Flat", "IVF1024,PQ64", "HNSW32").
  std::string faiss_factory;
  // Faiss search-time parameters in the order given (ParameterSpace names: nprobe, efSearch, ...).
  std::vector<std::pair<std::string, std::string>> parameters;

  bool exact() const { return faiss_factory.empty(); }
  // "exact", or "faiss:" + factory + ";key=value" per parameter: what --search takes and results.json records.
  std::string text() const;
};

// Reads --search: "exact" or "faiss:FACTORY[;KEY=VALUE]...". Throws vprbench::Error with one line naming the
// option and the problem (an empty factory, a parameter without '=' or with a non-numeric value).
SearchBackend parse_search_backend(const std::string& text);

}  // namespace vprbench
