// Where `vlp` finds its read-only data: the papers' reference tables and the
// Python scripts of the reproductions. They are installed as
// <prefix>/share/vlp/ beside <prefix>/bin/vlp (GNUInstallDirs), and the build
// stages the same layout (<build>/bin/vlp, <build>/share/vlp/), so a built,
// installed or moved `vlp` finds them from its own executable's path: no
// source- or build-tree path is compiled in.
#pragma once

#include <string>

namespace vlp {

// <directory of the running executable>/../share/vlp, or $VLP_DATA_DIR when
// set (for running a test binary that is not `vlp` against the source tree).
std::string DataDir();

// DataDir() + "/" + relative.
std::string DataPath(const std::string& relative);

}  // namespace vlp
