#pragma once
// SHA-256 through OpenSSL's libcrypto (EVP), which comes with libcurl4-openssl-dev's libssl-dev.
#include <filesystem>
#include <string>

namespace vprbench::catalogue {

// 64 lower-case hex digits.
std::string sha256_hex(const std::string& bytes);
// Of a file's contents, read in 1 MiB blocks; vprbench::Error naming the file when it cannot be read.
std::string sha256_file_hex(const std::filesystem::path& file);

}  // namespace vprbench::catalogue
