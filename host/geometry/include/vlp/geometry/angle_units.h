// Degrees and radians, defined once for the host: files and reports speak
// degrees, the models radians. Convert with x * kRadiansPerDegree or
// x * kDegreesPerRadian; code that divides (x / kRadiansPerDegree) keeps
// doing so, as that is not always the same double and results stay bit for
// bit what they were.
#pragma once

namespace vlp::geometry {

inline constexpr double kPi = 3.14159265358979323846;  // M_PI's digits (M_PI is not standard C++)
inline constexpr double kRadiansPerDegree = kPi / 180.0;
inline constexpr double kDegreesPerRadian = 180.0 / kPi;

}  // namespace vlp::geometry
