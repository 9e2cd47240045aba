#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/dataset/radius_positives.h"

// NetVLAD's dbStruct, as Pittsburgh (pitts30k_*.mat, pitts250k_*.mat) and Tokyo 24/7 (tokyo247.mat) ship it:
// a MATLAB struct `dbStruct` with whichSet, dbImage (cell of N names), utmDb (2 x N), qImage (cell of M
// names), utmQ (2 x M), numImages, numQueries, posDistThr, posDistSqThr, nonTrivPosDistSqThr. Read with
// libmatio, MAT v5 and v7.3 (HDF5) alike.
namespace vprbench {

struct DbStruct {
  std::string which_set;  // "" when the file has no whichSet
  std::vector<std::string> db_images;
  std::vector<PlanarPoint> utm_db;
  std::vector<std::string> q_images;
  std::vector<PlanarPoint> utm_q;
  std::optional<double> pos_dist_thr;  // metres; absent when the file has no posDistThr
};

// Reads `file`. Throws vprbench::Error with one line naming the file and the field on anything else: not a
// MAT file, no dbStruct variable, a missing or mistyped field, utmDb/utmQ not 2 x N, numImages or numQueries
// disagreeing with the lists, a name that is not a row of characters.
DbStruct read_dbstruct_mat(const std::filesystem::path& file);

}  // namespace vprbench
