// Listing a template folder's images: an entry named like an image that is not one, and a query/ that
// is not a folder, get their true cause naming the path, never "image missing" or an internal error.
#include <gtest/gtest.h>

#include <fstream>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/dataset/synthetic_dataset.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;

class ImageListing : public ::testing::Test {
 protected:
  void SetUp() override {
    write_synthetic_dataset(
        root, {.frames = 4, .width = 32, .height = 24, .stride = 16, .lateral_shift_x = 2, .lateral_shift_y = 2});
  }
  std::string load_error() {
    try {
      load_dataset(root);
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  }
  testing::TempDir dir;
  const fs::path root = dir.path() / "route";
  const fs::path query = root / "query";
};

TEST_F(ImageListing, DirectoryNamedLikeAnImageIsNotAGap) {
  fs::remove(query / "2.png");
  fs::create_directory(query / "2.png");
  // Before: "query/2.png: image missing (indices jump from 1 to 3; ...)".
  EXPECT_EQ(load_error(), (query / "2.png").string() + ": is a directory, not an image");
}

TEST_F(ImageListing, SymbolicLinkLoopNamesThePath) {
  fs::remove(query / "2.png");
  fs::create_symlink("2.png", query / "2.png");
  // Before: "internal error: filesystem error: status: Too many levels of symbolic links" (exit 2).
  EXPECT_EQ(load_error(),
            (query / "2.png").string() + ": cannot read: symbolic link loop (too many levels of symbolic links)");
}

TEST_F(ImageListing, DanglingLinkIsBroken) {
  fs::remove(query / "2.png");
  fs::create_symlink("gone.png", query / "2.png");
  EXPECT_EQ(load_error(), (query / "2.png").string() + ": broken symbolic link (its target does not exist)");
}

TEST_F(ImageListing, QueryThatIsAFileIsNotAFolder) {
  fs::remove_all(query);
  std::ofstream(query) << "not a folder\n";
  // Before: "route: has a ref/ folder but no query/ folder".
  EXPECT_EQ(load_error(), query.string() + ": is a file, not a folder of images");
  fs::remove_all(root / "ref");
  std::ofstream(root / "ref") << "not a folder\n";
  // Before: taken for ground truth alone, then "dataset has no query/ and ref/ images".
  EXPECT_EQ(load_error(), query.string() + ": is a file, not a folder of images");
}

TEST_F(ImageListing, QueryFolderThatIsALinkLoopNamesIt) {
  fs::remove_all(query);
  fs::create_symlink("query", query);
  EXPECT_EQ(load_error(),
            query.string() + ": cannot open folder: symbolic link loop (too many levels of symbolic links)");
}

TEST_F(ImageListing, DatasetPathThatIsAFileIsNotAFolder) {
  std::ofstream(dir.path() / "file") << "x\n";
  try {
    load_dataset(dir.path() / "file");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "file").string() + ": is not a folder (a dataset is a folder)");
  }
}

}  // namespace
}  // namespace vprbench
