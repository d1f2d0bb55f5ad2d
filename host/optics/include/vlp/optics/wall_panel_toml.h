// A wall panel's TOML keys: one reader and one writer for scenario.toml's
// [wall] (the truth the simulator renders) and calib.toml's [[wall]] (the
// wall as the site's owner knows it, with the reflectance's uncertainty):
// docs/scenario.md, docs/calib-toml.md.
#pragma once

#include <ostream>

#include "vlp/common/toml_reader.h"
#include "vlp/optics/wall_reflection.h"

namespace vlp::optics {

enum class WallKeys {
  kTruth,    // corner_mm edge_u_mm edge_v_mm reflectance patches_u patches_v
  kAsKnown,  // the same and reflectance_sigma
};

// Reads and checks the table's keys (then Finish()es it): one-line errors
// naming the file, line and key.
WallPanel ReadWallPanel(const TomlTable& t, WallKeys keys);
// The keys, one `key = value` line each (17 significant digits).
void WriteWallPanel(std::ostream& out, const WallPanel& w, WallKeys keys);

}  // namespace vlp::optics
