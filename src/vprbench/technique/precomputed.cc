#include "vprbench/technique/precomputed.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>
#include <string_view>

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"
#include "vprbench/io/npz.h"
#include "vprbench/io/pickle.h"
#include "vprbench/search/dense_scorer.h"
#include "vprbench/technique/entries.h"

namespace vprbench {

namespace fs = std::filesystem;

namespace {

constexpr const char* kVprBenchFile = "precomputed_data_corrected.npy";

std::string resolve(const std::string& path, const std::string& dataset_name) {
  std::string out = path;
  for (auto pos = out.find("{dataset}"); pos != std::string::npos; pos = out.find("{dataset}"))
    out.replace(pos, 9, dataset_name);
  return out;
}

// Form (a): VPR-Bench's pickled 6-item object array.
TechniqueOutput load_vprbench_array(const NpyArray& array, const fs::path& file) {
  if (array.kind != NpyArray::Kind::kObject || array.objects.size() != 6)
    throw Error(file.string() + ": expected VPR-Bench matching data (object array of 6 items), got dtype '" +
                array.descr + "' with " + std::to_string(array.size()) + " items");
  const auto& scores_value = array.objects[3];
  if (!scores_value || scores_value->type != PyValue::Type::kArray || !scores_value->array ||
      scores_value->array->shape.size() != 2 || !scores_value->array->is_numeric())
    throw Error(file.string() + ": item 3 (all scores) is not a 2-d numeric array");
  const NpyArray& all = *scores_value->array;
  TechniqueOutput output;
  ScoreMatrix scores(all.shape[0], all.shape[1]);
  scores.values = all.to_doubles();
  output.scorer = std::make_shared<MatrixScorer>(std::move(scores));
  output.scores_precomputed = true;

  const auto& query_indices = array.objects[0];
  if (query_indices && query_indices->type == PyValue::Type::kArray && query_indices->array &&
      query_indices->array->size() != all.shape[0])
    throw Error(file.string() + ": item 0 lists " + std::to_string(query_indices->array->size()) +
                " queries but the score matrix has " + std::to_string(all.shape[0]) + " rows");
  try {
    output.timing.encode_s_per_image = array.objects[4]->to_double();
    output.timing.match_s_per_pair = array.objects[5]->to_double();
  } catch (const Error&) {
    throw Error(file.string() + ": items 4 and 5 (mean encoding and matching time) are not numbers");
  }
  output.timing.source = "precomputed file (the original's timers)";
  // DenseVLAD and AP-GeM files carry the same made-up figures: say so rather than present them as measured.
  if (output.timing.encode_s_per_image == 1.33 && output.timing.match_s_per_pair == 7e-05)
    output.timing.source = "precomputed file: placeholder times (1.33 s, 7e-05 s), not measurements";
  return output;
}

// Form (b): a plain similarity (or distance) matrix.
TechniqueOutput load_matrix_array(const NpyArray& array, const std::string& name, bool distance) {
  if (array.shape.size() != 2 || !array.is_numeric())
    throw Error(name + ": expected a 2-d numeric (Q, R) score matrix, got dtype '" + array.descr + "' with " +
                std::to_string(array.shape.size()) + " dimensions");
  TechniqueOutput output;
  ScoreMatrix scores(array.shape[0], array.shape[1]);
  scores.values = array.to_doubles();
  if (distance)
    for (double& v : scores.values) v = -v;
  output.scorer = std::make_shared<MatrixScorer>(std::move(scores));
  output.scores_precomputed = true;
  output.timing.source = "unknown (plain score matrix)";
  return output;
}

// An (N, D) float descriptor matrix as float32 (the search normalises the rows for cosine; a zero row scores
// NaN, its cosine being undefined). `name` names the array in messages: the file, or "FILE.npz: array 'query'".
struct Descriptors {
  DenseMatrix matrix;
  std::size_t item_size = 4;
};

Descriptors dense_descriptors(NpyFloatMatrix array, const std::string& name) {
  if (array.shape.size() != 2 || !array.is_float)
    throw Error(name + ": expected a 2-d float16/float32/float64 (N, D) descriptor matrix, got dtype '" + array.descr +
                "' with " + std::to_string(array.shape.size()) + " dimensions");
  Descriptors d;
  d.item_size = array.item_size;
  d.matrix.rows = array.shape[0];
  d.matrix.dims = array.shape[1];
  d.matrix.values = std::move(array.values);
  for (std::size_t i = 0; i < d.matrix.rows; ++i) {
    const float* row = d.matrix.row(i);
    for (std::size_t k = 0; k < d.matrix.dims; ++k)
      if (!std::isfinite(row[k])) throw Error(name + ": row " + std::to_string(i) + " holds NaN or infinity");
  }
  return d;
}

const char* float_dtype_name(std::size_t item_size) {
  return item_size == 8 ? "float64" : item_size == 2 ? "float16" : "float32";
}

fs::path find_descriptor_file(const fs::path& dir, const std::vector<std::string>& names) {
  for (const auto& name : names)
    if (fs::exists(dir / name)) return dir / name;
  return {};
}

// The names descriptor matrices go by, in the order they are looked for (a folder's files add ".npy").
const std::vector<std::string> kQueryNames = {"query", "queries", "queries_descriptors"};
const std::vector<std::string> kRefNames = {"ref", "database", "database_descriptors"};

std::vector<std::string> with_npy(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& name : names) out.push_back(name + ".npy");
  return out;
}

// Form (c): descriptors matched by cosine similarity, streamed by the search (float32 sgemm in blocks). `source`
// says where they came from (DescriptorInfo).
TechniqueOutput match_descriptors(Descriptors queries, const std::string& query_name, Descriptors refs,
                                  const std::string& ref_name, const std::string& source) {
  const std::size_t dq = queries.matrix.dims;
  if (dq != refs.matrix.dims)
    throw Error(query_name + ": descriptors have " + std::to_string(dq) + " dims but " + ref_name + " has " +
                std::to_string(refs.matrix.dims));
  TechniqueOutput output;
  const std::size_t item_size = queries.item_size;
  output.scorer = std::make_shared<DenseScorer>(std::move(queries.matrix), std::move(refs.matrix),
                                                DenseSimilarity::kCosine, /*threads=*/0);
  output.match_time_from_scorer = true;
  output.timing.source = "matching measured here (cosine, float32 BLAS sgemm in blocks); encoding unknown";
  output.descriptor = DescriptorInfo{dq, dq * item_size, float_dtype_name(item_size), "loaded from " + source};
  return output;
}

TechniqueOutput load_descriptor_pair(const fs::path& query_file, const fs::path& ref_file) {
  Descriptors queries = dense_descriptors(read_npy_float_matrix(query_file), query_file.string());
  Descriptors refs = dense_descriptors(read_npy_float_matrix(ref_file), ref_file.string());
  return match_descriptors(std::move(queries), query_file.string(), std::move(refs), ref_file.string(),
                           query_file.filename().string());
}

// A .npz bundle (np.savez / np.savez_compressed): descriptor arrays under the names a folder's files have
// (query/ref, queries/database, queries_descriptors/database_descriptors), or a `similarity` matrix.
TechniqueOutput load_npz(const fs::path& file, bool distance) {
  const auto wanted = [](const std::string& name) {
    return name == "similarity" || std::find(kQueryNames.begin(), kQueryNames.end(), name) != kQueryNames.end() ||
           std::find(kRefNames.begin(), kRefNames.end(), name) != kRefNames.end();
  };
  const NpzArchive npz = read_npz(file, wanted);
  const auto first_of = [&npz](const std::vector<std::string>& names) -> std::string {
    for (const auto& name : names)
      if (npz.arrays.count(name)) return name;
    return {};
  };
  const std::string query = first_of(kQueryNames), ref = first_of(kRefNames);
  const auto array_name = [&file](const std::string& name) { return file.string() + ": array '" + name + "'"; };
  if (!query.empty() && !ref.empty())
    return match_descriptors(dense_descriptors(float_matrix_of(npz.arrays.at(query)), array_name(query)),
                             array_name(query), dense_descriptors(float_matrix_of(npz.arrays.at(ref)), array_name(ref)),
                             array_name(ref), file.filename().string() + " (" + query + ", " + ref + ")");
  if (npz.arrays.count("similarity"))
    return load_matrix_array(npz.arrays.at("similarity"), array_name("similarity"), distance);
  std::string names;
  for (const auto& name : npz.names) names += (names.empty() ? "'" : ", '") + name + "'";
  throw Error(file.string() + ": .npz holds " + names +
              "; expected descriptor arrays 'query' + 'ref' (or 'queries_descriptors' + 'database_descriptors') "
              "or a 'similarity' matrix");
}

}  // namespace

TechniqueOutput load_precomputed(const PrecomputedOptions& options, const std::string& dataset_name) {
  const fs::path path = resolve(options.path, dataset_name);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path.string() + ": precomputed data not found");
  if (fs::is_directory(path, ec)) {
    if (fs::exists(path / kVprBenchFile))
      return load_vprbench_array(read_npy(path / kVprBenchFile), path / kVprBenchFile);
    const auto query = find_descriptor_file(path, with_npy(kQueryNames));
    const auto ref = find_descriptor_file(path, with_npy(kRefNames));
    if (!query.empty() && !ref.empty()) return load_descriptor_pair(query, ref);
    if (fs::exists(path / "similarity.npy"))
      return load_matrix_array(read_npy(path / "similarity.npy", false), (path / "similarity.npy").string(),
                               options.distance);
    throw Error(path.string() + ": folder holds none of " + kVprBenchFile +
                ", query.npy + ref.npy (descriptors), similarity.npy (score matrix)");
  }
  if (path.extension() == ".npz") return load_npz(path, options.distance);
  // A single file: VPR-Bench's object array or a plain matrix, told apart by its dtype.
  const NpyArray array = read_npy(path, /*allow_objects=*/true);
  if (array.kind == NpyArray::Kind::kObject) return load_vprbench_array(array, path);
  return load_matrix_array(array, path.string(), options.distance);
}

PrecomputedTechnique::PrecomputedTechnique(PrecomputedOptions options) : options_(std::move(options)) {}

std::string PrecomputedTechnique::name() const {
  if (!options_.name.empty()) return options_.name;
  fs::path path(options_.path);
  if (path.filename().empty()) path = path.parent_path();  // "dir/" -> "dir"
  const std::string file = path.filename().string();
  if (file == kVprBenchFile || file == "similarity.npy") return path.parent_path().filename().string();
  return path.has_extension() ? path.stem().string() : file;
}

std::string PrecomputedTechnique::spec() const {
  std::string spec = "precomputed:" + options_.path;
  if (options_.distance) spec += ",distance=true";
  if (!options_.name.empty()) spec += ",name=" + options_.name;
  return spec;
}

TechniqueOutput PrecomputedTechnique::evaluate(const Dataset& dataset, const RunContext&) {
  TechniqueOutput output = load_precomputed(options_, dataset.name);
  const auto resolved = resolve(options_.path, dataset.name);
  const std::size_t rows = output.scorer->num_queries(), cols = output.scorer->num_refs();
  if (rows != dataset.num_queries || (dataset.num_refs != 0 && cols != dataset.num_refs))
    throw Error(resolved + ": scores are " + std::to_string(rows) + " x " + std::to_string(cols) +
                " (queries x refs) but dataset '" + dataset.name + "' has " + std::to_string(dataset.num_queries) +
                " queries x " + (dataset.num_refs ? std::to_string(dataset.num_refs) : std::string("?")) + " refs");
  return output;
}

namespace {

// A spec parameter's name: what `,KEY=` after the path must look like to be read as a parameter.
bool is_parameter_name(std::string_view text) {
  if (text.empty() || !(std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_')) return false;
  return std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-'; });
}

struct PrecomputedArgument {
  std::string path;
  std::map<std::string, std::string> params;  // the ",key=value" parts after the path
};

// `precomputed:PATH[,key=value]...`: a path may hold ',' and '=' itself, so the parameters are read from
// the end: each trailing ",KEY=VALUE" whose KEY looks like a parameter name is one, when KEY is a known
// key or VALUE holds no '/' (so "/data/run,lr=0.1/x.npy" stays a path). Unknown keys are then refused
// with the known ones named, as every technique does, instead of becoming part of a path that is "not found".
PrecomputedArgument split_precomputed_argument(const std::string& spec_text, const std::string& argument,
                                               const std::vector<SpecParams::Known>& known) {
  PrecomputedArgument out;
  std::string rest = argument;
  for (auto comma = rest.rfind(','); comma != std::string::npos; comma = rest.rfind(',')) {
    const std::string part = rest.substr(comma + 1);
    const auto eq = part.find('=');
    if (eq == std::string::npos || !is_parameter_name(std::string_view(part).substr(0, eq))) break;
    const std::string key = part.substr(0, eq), value = part.substr(eq + 1);
    const bool known_key =
        std::any_of(known.begin(), known.end(), [&key](const SpecParams::Known& k) { return k.key == key; });
    if (!known_key && value.find('/') != std::string::npos) break;
    if (!out.params.emplace(key, value).second)
      throw Error("technique spec '" + spec_text + "': parameter '" + key + "' given twice");
    rest.resize(comma);
  }
  out.path = rest;
  return out;
}

PrecomputedOptions precomputed_options(const std::string& spec_text, const std::string& argument,
                                       const SpecParams& params) {
  const PrecomputedArgument parsed = split_precomputed_argument(spec_text, argument, params.known());
  // The given keys checked against the ones the entry asked for: the same "unknown parameter ... (known: ...)"
  // line as every other technique.
  SpecParams given("precomputed", parsed.params);
  for (const auto& k : params.known()) given.get_string(k.key, k.default_value, k.help);
  given.reject_unknown();
  if (parsed.params.count("path"))
    throw Error("technique spec '" + spec_text + "': give the path as precomputed:PATH, not as path=");
  PrecomputedOptions options;
  options.path = parsed.path;
  if (options.path.empty())
    throw Error("technique spec '" + spec_text + "': precomputed needs a path (precomputed:PATH)");
  if (const auto it = parsed.params.find("distance"); it != parsed.params.end()) {
    if (it->second != "true" && it->second != "false")
      throw Error("technique spec '" + spec_text + "': distance must be true or false");
    options.distance = it->second == "true";
  }
  if (const auto it = parsed.params.find("name"); it != parsed.params.end()) options.name = it->second;
  return options;
}

}  // namespace

TechniqueEntry precomputed_entry() {
  return {"precomputed",
          "scores made elsewhere: precomputed:PATH (VPR-Bench precomputed_data_corrected.npy or its folder; a (Q,R) "
          "similarity .npy, add ,distance=true for lower-is-better; or a folder with query.npy + ref.npy descriptors "
          "matched by cosine, or a .npz holding query + ref arrays; {dataset} in PATH becomes the dataset name; "
          ",name=NAME renames)",
          [](const TechniqueSpec& spec, SpecParams& params) -> std::unique_ptr<Technique> {
            params.get_string("path", "", "file or folder (the text after 'precomputed:')");
            params.get_bool("distance", false, "the matrix holds distances (lower = more similar)");
            params.get_string("name", "", "technique name in tables (default: the folder's name)");
            return std::make_unique<PrecomputedTechnique>(precomputed_options(spec.text, spec.argument, params));
          }};
}

}  // namespace vprbench
