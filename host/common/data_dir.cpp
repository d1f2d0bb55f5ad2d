#include "vlp/common/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "vlp/common/error.h"

namespace vlp {

std::string DataDir() {
  if (const char* env = std::getenv("VLP_DATA_DIR"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("/proc/self/exe", "cannot find the running executable: " + ec.message());
  // The executable's real folder: a symlink to vlp (e.g. in ~/bin) still finds
  // the data of the tree it points into.
  return (exe.parent_path().parent_path() / "share" / "vlp").lexically_normal().string();
}

std::string DataPath(const std::string& relative) { return DataDir() + "/" + relative; }

}  // namespace vlp
