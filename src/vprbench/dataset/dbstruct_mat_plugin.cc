// libvprbench_mat.so: the one file linking libmatio and HDF5, whose libraries (libcurl, GnuTLS, Kerberos, ...
// through HDF5) cost every command about 10 ms of start-up. dbstruct_mat.cc dlopens it the first time a .mat
// file is read (dbstruct_mat_plugin_api.h).
#include <hdf5.h>
#include <matio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <tuple>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dbstruct_mat_plugin_api.h"

namespace vprbench {

namespace {

// libmatio reports through a log function (stderr by default): keep its last message for our one-line error.
std::string& dbstruct_matio_last_message() {
  static thread_local std::string message;
  return message;
}

void dbstruct_matio_log(int, char* message) { dbstruct_matio_last_message() = message ? message : ""; }

struct DbStructMatCloser {
  void operator()(mat_t* mat) const { Mat_Close(mat); }
};
struct DbStructVarFreer {
  void operator()(matvar_t* var) const { Mat_VarFree(var); }
};

[[noreturn]] void dbstruct_fail(const std::filesystem::path& file, const std::string& problem) {
  throw Error(file.string() + ": " + problem);
}

std::size_t dbstruct_num_elements(const matvar_t* var) {
  std::size_t n = 1;
  for (int i = 0; i < var->rank; ++i) n *= var->dims[i];
  return n;
}

std::string dbstruct_dims(const matvar_t* var) {
  std::string text;
  for (int i = 0; i < var->rank; ++i) text.append(i ? " x " : "").append(std::to_string(var->dims[i]));
  return text;
}

// Every element of a real numeric array, in MATLAB's column-major order, as double.
std::vector<double> dbstruct_numbers(const std::filesystem::path& file, const std::string& field, const matvar_t* var) {
  if (var->isComplex) dbstruct_fail(file, "dbStruct." + field + " is complex, expected real numbers");
  const std::size_t n = dbstruct_num_elements(var);
  std::vector<double> out(n);
  if (n > 0 && var->data == nullptr) dbstruct_fail(file, "dbStruct." + field + " has no data");
  auto copy = [&](auto* data) {
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<double>(data[i]);
  };
  switch (var->class_type) {
    case MAT_C_DOUBLE:
      copy(static_cast<const double*>(var->data));
      break;
    case MAT_C_SINGLE:
      copy(static_cast<const float*>(var->data));
      break;
    case MAT_C_INT8:
      copy(static_cast<const std::int8_t*>(var->data));
      break;
    case MAT_C_UINT8:
      copy(static_cast<const std::uint8_t*>(var->data));
      break;
    case MAT_C_INT16:
      copy(static_cast<const std::int16_t*>(var->data));
      break;
    case MAT_C_UINT16:
      copy(static_cast<const std::uint16_t*>(var->data));
      break;
    case MAT_C_INT32:
      copy(static_cast<const std::int32_t*>(var->data));
      break;
    case MAT_C_UINT32:
      copy(static_cast<const std::uint32_t*>(var->data));
      break;
    case MAT_C_INT64:
      copy(static_cast<const std::int64_t*>(var->data));
      break;
    case MAT_C_UINT64:
      copy(static_cast<const std::uint64_t*>(var->data));
      break;
    default:
      dbstruct_fail(file, "dbStruct." + field + " is not a numeric array");
  }
  for (double v : out)
    if (!std::isfinite(v)) dbstruct_fail(file, "dbStruct." + field + " holds a value that is not finite");
  return out;
}

void dbstruct_append_utf8(std::string& out, std::uint32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

// A MATLAB char row (1 x L) as UTF-8: v5 files (scipy) hold UTF-8 bytes, v7.3 files UTF-16 code units.
std::string dbstruct_text(const std::filesystem::path& file, const std::string& what, const matvar_t* var) {
  if (var == nullptr || var->class_type != MAT_C_CHAR) dbstruct_fail(file, what + " is not a character array");
  const std::size_t n = dbstruct_num_elements(var);
  if (n > 0 && (var->rank != 2 || var->dims[0] != 1))
    dbstruct_fail(file, what + " is a " + dbstruct_dims(var) + " character array, expected one row");
  if (n == 0) return "";
  if (var->data == nullptr) dbstruct_fail(file, what + " has no data");
  std::string out;
  switch (var->data_type) {
    case MAT_T_UTF8:
    case MAT_T_UINT8:
    case MAT_T_INT8: {
      // matio counts UTF-8 bytes in nbytes; dims count characters.
      const std::size_t bytes = var->nbytes > 0 ? var->nbytes : n;
      out.assign(static_cast<const char*>(var->data), bytes);
      break;
    }
    case MAT_T_UINT16:
    case MAT_T_INT16:
    case MAT_T_UTF16: {
      const auto* units = static_cast<const std::uint16_t*>(var->data);
      for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t c = units[i];
        if (c >= 0xD800 && c < 0xDC00 && i + 1 < n && units[i + 1] >= 0xDC00 && units[i + 1] < 0xE000)
          c = 0x10000 + ((c - 0xD800) << 10) + (units[++i] - 0xDC00);
        dbstruct_append_utf8(out, c);
      }
      break;
    }
    default:
      dbstruct_fail(file, what + " has characters of an unsupported encoding");
  }
  while (!out.empty() && out.back() == '\0') out.pop_back();
  return out;
}

const matvar_t* dbstruct_field(const std::filesystem::path& file, matvar_t* db, const char* name, bool required) {
  const matvar_t* field = Mat_VarGetStructFieldByName(db, name, 0);
  if (field == nullptr && required) dbstruct_fail(file, std::string("dbStruct has no field ") + name);
  return field;
}

// Names are read under the dataset folder: an empty one, or one that leaves it (absolute, or through ".."), is refused.
void dbstruct_check_name(const std::filesystem::path& file, const std::string& what, const std::string& name) {
  if (name.empty()) dbstruct_fail(file, what + " is an empty image name");
  const std::filesystem::path name_path(name);
  if (name_path.is_absolute() ||
      std::any_of(name_path.begin(), name_path.end(), [](const std::filesystem::path& part) { return part == ".."; }))
    dbstruct_fail(file, what + " '" + name + "' is not a path inside the dataset folder");
}

std::vector<std::string> dbstruct_names(const std::filesystem::path& file, matvar_t* db, const char* name) {
  matvar_t* cell = const_cast<matvar_t*>(dbstruct_field(file, db, name, true));
  if (cell->class_type != MAT_C_CELL)
    dbstruct_fail(file, std::string("dbStruct.") + name + " is not a cell array of image names");
  const std::size_t n = dbstruct_num_elements(cell);
  if (n > 0 && (cell->rank != 2 || (cell->dims[0] != 1 && cell->dims[1] != 1)))
    dbstruct_fail(file, std::string("dbStruct.") + name + " is " + dbstruct_dims(cell) + ", expected N x 1");
  std::vector<std::string> names(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string what = std::string("dbStruct.") + name + "{" + std::to_string(i + 1) + "}";
    names[i] = dbstruct_text(file, what, Mat_VarGetCell(cell, static_cast<int>(i)));
    dbstruct_check_name(file, what, names[i]);
  }
  return names;
}

std::vector<PlanarPoint> dbstruct_utm(const std::filesystem::path& file, matvar_t* db, const char* name,
                                      const char* names_field, std::size_t count) {
  const matvar_t* var = dbstruct_field(file, db, name, true);
  const std::vector<double> v = dbstruct_numbers(file, name, var);
  if (!(count == 0 && v.empty()) && (var->rank != 2 || var->dims[0] != 2 || var->dims[1] != count))
    dbstruct_fail(file, std::string("dbStruct.") + name + " is " + dbstruct_dims(var) + ", expected 2 x " +
                            std::to_string(count) + " (easting; northing of each of the " + std::to_string(count) +
                            " " + names_field + " names)");
  std::vector<PlanarPoint> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = PlanarPoint{.east = v[2 * i], .north = v[2 * i + 1]};
  return out;
}

std::optional<double> dbstruct_scalar(const std::filesystem::path& file, matvar_t* db, const char* name) {
  const matvar_t* var = dbstruct_field(file, db, name, false);
  if (var == nullptr) return std::nullopt;
  const std::vector<double> v = dbstruct_numbers(file, name, var);
  if (v.size() != 1)
    dbstruct_fail(file, std::string("dbStruct.") + name + " is " + dbstruct_dims(var) + ", expected a scalar");
  return v[0];
}

void dbstruct_check_count(const std::filesystem::path& file, matvar_t* db, const char* name, const char* names_field,
                          std::size_t count) {
  const auto value = dbstruct_scalar(file, db, name);
  if (value && *value != static_cast<double>(count))
    dbstruct_fail(file, std::string("dbStruct.") + name + " is " + std::to_string(static_cast<long long>(*value)) +
                            " but dbStruct." + names_field + " lists " + std::to_string(count) + " images");
}

// MAT v7.3 (HDF5), read with HDF5 itself: libmatio names every cell element it dereferences with H5Iget_name,
// which searches the whole file for each one, so that reading a cell of N names costs O(N^2) (20000 names: more
// than ten minutes; Pittsburgh 250k's would take days). Here a cell's N object references are read in one call
// and each dereferenced directly: O(N). MATLAB's layout: a struct is a group, its fields datasets with a
// MATLAB_class attribute; a cell is a dataset of object references into #refs#; a char row is a uint16 dataset of
// L x 1 (HDF5's dims are MATLAB's reversed); an empty array has a MATLAB_empty attribute.
struct DbStructH5Id {
  hid_t id = -1;
  herr_t (*close)(hid_t) = nullptr;
  DbStructH5Id(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  DbStructH5Id(const DbStructH5Id&) = delete;
  DbStructH5Id& operator=(const DbStructH5Id&) = delete;
  ~DbStructH5Id() {
    if (id >= 0 && close) close(id);
  }
};

// MATLAB's dims of a dataset (HDF5's reversed).
std::vector<std::size_t> dbstruct_h5_dims(hid_t dataset) {
  DbStructH5Id space(H5Dget_space(dataset), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id);
  std::vector<hsize_t> dims(rank > 0 ? static_cast<std::size_t>(rank) : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space.id, dims.data(), nullptr);
  return std::vector<std::size_t>(dims.rbegin(), dims.rend());
}

std::string dbstruct_h5_dims_text(const std::vector<std::size_t>& dims) {
  std::string text;
  for (std::size_t i = 0; i < dims.size(); ++i) text.append(i ? " x " : "").append(std::to_string(dims[i]));
  return text;
}

std::size_t dbstruct_h5_count(const std::vector<std::size_t>& dims) {
  std::size_t n = 1;
  for (const std::size_t d : dims) n *= d;
  return n;
}

bool dbstruct_h5_is_empty(hid_t object) { return H5Aexists(object, "MATLAB_empty") > 0; }

std::string dbstruct_h5_class(hid_t object) {
  if (H5Aexists(object, "MATLAB_class") <= 0) return "";
  DbStructH5Id attribute(H5Aopen(object, "MATLAB_class", H5P_DEFAULT), H5Aclose);
  DbStructH5Id type(H5Aget_type(attribute.id), H5Tclose);
  if (H5Tget_class(type.id) != H5T_STRING) return "";
  const std::size_t size = H5Tget_size(type.id);
  std::string text(size, '\0');
  DbStructH5Id memory(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(memory.id, size);
  if (H5Aread(attribute.id, memory.id, text.data()) < 0) return "";
  while (!text.empty() && text.back() == '\0') text.pop_back();
  return text;
}

// The field `name` of the dbStruct group, opened as a dataset; -1 when absent (an error when required).
hid_t dbstruct_h5_field(const std::filesystem::path& file, hid_t group, const char* name, bool required) {
  if (H5Lexists(group, name, H5P_DEFAULT) <= 0) {
    if (required) dbstruct_fail(file, std::string("dbStruct has no field ") + name);
    return -1;
  }
  H5O_info_t info;
  if (H5Oget_info_by_name(group, name, &info, H5P_DEFAULT) < 0 || info.type != H5O_TYPE_DATASET)
    dbstruct_fail(file, std::string("dbStruct.") + name + " is not an array");
  return H5Dopen2(group, name, H5P_DEFAULT);
}

// A char array dataset as UTF-8 (UTF-16 code units, as MATLAB writes them).
std::string dbstruct_h5_text(const std::filesystem::path& file, const std::string& what, hid_t dataset) {
  if (dbstruct_h5_class(dataset) != "char") dbstruct_fail(file, what + " is not a character array");
  if (dbstruct_h5_is_empty(dataset)) return "";
  const auto dims = dbstruct_h5_dims(dataset);
  const std::size_t n = dbstruct_h5_count(dims);
  if (n > 0 && (dims.size() != 2 || dims[0] != 1))
    dbstruct_fail(file, what + " is a " + dbstruct_h5_dims_text(dims) + " character array, expected one row");
  std::vector<std::uint16_t> units(n);
  if (n > 0 && H5Dread(dataset, H5T_NATIVE_UINT16, H5S_ALL, H5S_ALL, H5P_DEFAULT, units.data()) < 0)
    dbstruct_fail(file, what + " cannot be read as characters");
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t c = units[i];
    if (c >= 0xD800 && c < 0xDC00 && i + 1 < n && units[i + 1] >= 0xDC00 && units[i + 1] < 0xE000)
      c = 0x10000 + ((c - 0xD800) << 10) + (units[++i] - 0xDC00);
    dbstruct_append_utf8(out, c);
  }
  while (!out.empty() && out.back() == '\0') out.pop_back();
  return out;
}

// A real numeric dataset as doubles, in MATLAB's column-major order (HDF5's row-major of the reversed dims).
std::vector<double> dbstruct_h5_numbers(const std::filesystem::path& file, const std::string& field, hid_t dataset,
                                        std::vector<std::size_t>& dims) {
  DbStructH5Id type(H5Dget_type(dataset), H5Tclose);
  const H5T_class_t type_class = H5Tget_class(type.id);
  if (type_class != H5T_INTEGER && type_class != H5T_FLOAT)
    dbstruct_fail(file, "dbStruct." + field + " is not a numeric array");
  if (dbstruct_h5_is_empty(dataset)) {
    dims = {0, 0};
    return {};
  }
  dims = dbstruct_h5_dims(dataset);
  std::vector<double> out(dbstruct_h5_count(dims));
  if (!out.empty() && H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    dbstruct_fail(file, "dbStruct." + field + " cannot be read as numbers");
  for (double v : out)
    if (!std::isfinite(v)) dbstruct_fail(file, "dbStruct." + field + " holds a value that is not finite");
  return out;
}

std::optional<double> dbstruct_h5_scalar(const std::filesystem::path& file, hid_t group, const char* name) {
  const hid_t id = dbstruct_h5_field(file, group, name, false);
  if (id < 0) return std::nullopt;
  DbStructH5Id dataset(id, H5Dclose);
  std::vector<std::size_t> dims;
  const auto v = dbstruct_h5_numbers(file, name, dataset.id, dims);
  if (v.size() != 1)
    dbstruct_fail(file, std::string("dbStruct.") + name + " is " + dbstruct_h5_dims_text(dims) + ", expected a scalar");
  return v[0];
}

std::vector<std::string> dbstruct_h5_names(const std::filesystem::path& file, hid_t group, const char* name) {
  DbStructH5Id dataset(dbstruct_h5_field(file, group, name, true), H5Dclose);
  DbStructH5Id type(H5Dget_type(dataset.id), H5Tclose);
  if (dbstruct_h5_class(dataset.id) != "cell" || H5Tget_class(type.id) != H5T_REFERENCE)
    dbstruct_fail(file, std::string("dbStruct.") + name + " is not a cell array of image names");
  if (dbstruct_h5_is_empty(dataset.id)) return {};
  const auto dims = dbstruct_h5_dims(dataset.id);
  const std::size_t n = dbstruct_h5_count(dims);
  if (n > 0 && (dims.size() != 2 || (dims[0] != 1 && dims[1] != 1)))
    dbstruct_fail(file, std::string("dbStruct.") + name + " is " + dbstruct_h5_dims_text(dims) + ", expected N x 1");
  std::vector<hobj_ref_t> refs(n);
  if (n > 0 && H5Dread(dataset.id, H5T_STD_REF_OBJ, H5S_ALL, H5S_ALL, H5P_DEFAULT, refs.data()) < 0)
    dbstruct_fail(file, std::string("dbStruct.") + name + " cannot be read (its cell references)");
  std::vector<std::string> names(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string what = std::string("dbStruct.") + name + "{" + std::to_string(i + 1) + "}";
    const hid_t element = H5Rdereference2(dataset.id, H5P_DEFAULT, H5R_OBJECT, &refs[i]);
    if (element < 0) dbstruct_fail(file, what + " is a reference that leads nowhere");
    DbStructH5Id object(element, H5Oclose);
    if (H5Iget_type(object.id) != H5I_DATASET) dbstruct_fail(file, what + " is not a character array");
    names[i] = dbstruct_h5_text(file, what, object.id);
    dbstruct_check_name(file, what, names[i]);
  }
  return names;
}

std::vector<PlanarPoint> dbstruct_h5_utm(const std::filesystem::path& file, hid_t group, const char* name,
                                         const char* names_field, std::size_t count) {
  DbStructH5Id dataset(dbstruct_h5_field(file, group, name, true), H5Dclose);
  std::vector<std::size_t> dims;
  const std::vector<double> v = dbstruct_h5_numbers(file, name, dataset.id, dims);
  if (!(count == 0 && v.empty()) && (dims.size() != 2 || dims[0] != 2 || dims[1] != count))
    dbstruct_fail(file, std::string("dbStruct.") + name + " is " + dbstruct_h5_dims_text(dims) + ", expected 2 x " +
                            std::to_string(count) + " (easting; northing of each of the " + std::to_string(count) +
                            " " + names_field + " names)");
  std::vector<PlanarPoint> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = PlanarPoint{.east = v[2 * i], .north = v[2 * i + 1]};
  return out;
}

DbStruct read_dbstruct_h5(const std::filesystem::path& file) {
  DbStructH5Id h5(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (h5.id < 0) dbstruct_fail(file, "cannot read as a MATLAB v7.3 .mat file (HDF5)");
  if (H5Lexists(h5.id, "dbStruct", H5P_DEFAULT) <= 0)
    dbstruct_fail(file, "has no variable dbStruct (a NetVLAD dbStruct .mat, as Pittsburgh and Tokyo 24/7 ship)");
  H5O_info_t info;
  if (H5Oget_info_by_name(h5.id, "dbStruct", &info, H5P_DEFAULT) < 0 || info.type != H5O_TYPE_GROUP)
    dbstruct_fail(file, "dbStruct is not a struct");
  DbStructH5Id group(H5Gopen2(h5.id, "dbStruct", H5P_DEFAULT), H5Gclose);
  DbStruct out;
  if (const hid_t which = dbstruct_h5_field(file, group.id, "whichSet", false); which >= 0) {
    DbStructH5Id dataset(which, H5Dclose);
    out.which_set = dbstruct_h5_text(file, "dbStruct.whichSet", dataset.id);
  }
  out.db_images = dbstruct_h5_names(file, group.id, "dbImage");
  out.q_images = dbstruct_h5_names(file, group.id, "qImage");
  out.utm_db = dbstruct_h5_utm(file, group.id, "utmDb", "dbImage", out.db_images.size());
  out.utm_q = dbstruct_h5_utm(file, group.id, "utmQ", "qImage", out.q_images.size());
  for (const auto& [field, names_field, count] : {std::tuple{"numImages", "dbImage", out.db_images.size()},
                                                  std::tuple{"numQueries", "qImage", out.q_images.size()}}) {
    const auto value = dbstruct_h5_scalar(file, group.id, field);
    if (value && *value != static_cast<double>(count))
      dbstruct_fail(file, std::string("dbStruct.") + field + " is " + std::to_string(static_cast<long long>(*value)) +
                              " but dbStruct." + names_field + " lists " + std::to_string(count) + " images");
  }
  out.pos_dist_thr = dbstruct_h5_scalar(file, group.id, "posDistThr");
  return out;
}
DbStruct read_dbstruct_mat_here(const std::filesystem::path& file) {
  // libmatio's messages are kept for our error line, and HDF5's own error stack (v7.3 files), printed to
  // stderr by default, is silenced: the one-line error says what is wrong.
  static const bool log_installed =
      (Mat_LogInitFunc("vprbench", dbstruct_matio_log), H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr), true);
  (void)log_installed;
  dbstruct_matio_last_message().clear();
  if (H5Fis_hdf5(file.c_str()) > 0) {
    DbStruct out = read_dbstruct_h5(file);
    if (out.pos_dist_thr && !(*out.pos_dist_thr >= 0))
      dbstruct_fail(file, "dbStruct.posDistThr is negative, expected a distance in metres");
    return out;
  }
  std::unique_ptr<mat_t, DbStructMatCloser> mat(Mat_Open(file.c_str(), MAT_ACC_RDONLY));
  if (!mat) {
    const std::string why = dbstruct_matio_last_message();
    dbstruct_fail(file, "cannot read as a MATLAB .mat file (v5 or v7.3)" + (why.empty() ? "" : ": " + why));
  }
  std::unique_ptr<matvar_t, DbStructVarFreer> db(Mat_VarRead(mat.get(), "dbStruct"));
  if (!db) dbstruct_fail(file, "has no variable dbStruct (a NetVLAD dbStruct .mat, as Pittsburgh and Tokyo 24/7 ship)");
  if (db->class_type != MAT_C_STRUCT) dbstruct_fail(file, "dbStruct is not a struct");
  if (dbstruct_num_elements(db.get()) != 1)
    dbstruct_fail(file, "dbStruct is a " + dbstruct_dims(db.get()) + " struct array, expected 1 x 1");

  DbStruct out;
  if (const matvar_t* which = dbstruct_field(file, db.get(), "whichSet", false))
    out.which_set = dbstruct_text(file, "dbStruct.whichSet", which);
  out.db_images = dbstruct_names(file, db.get(), "dbImage");
  out.q_images = dbstruct_names(file, db.get(), "qImage");
  out.utm_db = dbstruct_utm(file, db.get(), "utmDb", "dbImage", out.db_images.size());
  out.utm_q = dbstruct_utm(file, db.get(), "utmQ", "qImage", out.q_images.size());
  dbstruct_check_count(file, db.get(), "numImages", "dbImage", out.db_images.size());
  dbstruct_check_count(file, db.get(), "numQueries", "qImage", out.q_images.size());
  out.pos_dist_thr = dbstruct_scalar(file, db.get(), "posDistThr");
  if (out.pos_dist_thr && !(*out.pos_dist_thr >= 0))
    dbstruct_fail(file, "dbStruct.posDistThr is negative, expected a distance in metres");
  return out;
}

bool dbstruct_mat_plugin_read(const std::filesystem::path& file, DbStruct* out, std::string* error) {
  try {
    *out = read_dbstruct_mat_here(file);
    return true;
  } catch (const std::exception& e) {  // Error and std::bad_alloc alike: no exception crosses the boundary
    *error = e.what();
    return false;
  }
}

}  // namespace
}  // namespace vprbench

extern "C" const vprbench::DbStructMatPluginApi* vprbench_dbstruct_mat_plugin_api() {
  static const vprbench::DbStructMatPluginApi api{vprbench::kDbStructMatPluginAbi, vprbench::dbstruct_mat_plugin_read};
  return &api;
}
