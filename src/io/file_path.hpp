// Splitting a path into its directory and its final name, as the kernel reads it (no
// normalization: "d/../a" stays "d/.." + "a").
#pragma once

#include <string>

namespace tiltsim::io {

// "a.csv" -> ".", "d/a.csv" -> "d", "/a.csv" -> "/", "d//a.csv" -> "d".
inline std::string parent_directory(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  const std::size_t end = path.find_last_not_of('/', slash);
  if (end == std::string::npos) return "/";
  return path.substr(0, end + 1);
}

// "d/a.csv" -> "a.csv"; "d/" -> "" (the path names a directory).
inline std::string final_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace tiltsim::io
