// Integrity of a fix (docs/geometry.md "Integrity"): a chi^2 test of the
// whitened residual, fault detection and exclusion by leave-one-out (as GNSS
// receivers' RAIM does), and the fix's quality figure.
#pragma once

#include <string>
#include <vector>

#include "vlp/locate/locate.h"

namespace vlp::locate {

// The chi^2 test's false-alarm probability per fix: a fault-free fix whose
// impact noise is as modelled fails it this often.
inline constexpr double kFalseAlarmPerFix = 1e-4;
// At or above this p-value the residual is fully consistent (quality's C = 1).
inline constexpr double kConsistentPValue = 0.05;

// The chi^2 value a fault-free fix exceeds with probability p_fa (dof >= 1).
double ChiSquaredThreshold(int dof, double p_fa = kFalseAlarmPerFix);
// P(chi^2_dof >= chi2), dof >= 1.
double ChiSquaredPValue(double chi2, int dof);

// round(100 C G): C = 1 at p >= kConsistentPValue, falling linearly in
// log p to 0 at kFalseAlarmPerFix (0 below), 0.5 when dof = 0 (unchecked);
// G = min(1, 2 / HDOP); at least 1 with a fix, 0 without.
int FixQuality(const Fix& fix);

enum class Verdict {
  kOk,            // the fix passes the test (or has no redundancy to test: dof 0)
  kExcluded,      // the fix passes without the emitters in `excluded`
  kInconsistent,  // the test fails and no single emitter's removal explains it
  kNoFix,         // no pose could be computed
};

struct CheckedFix {
  Fix fix;                    // with its quality; without the excluded emitters
  Verdict verdict = Verdict::kNoFix;
  std::vector<size_t> excluded;  // indexes into the observations the test removed
  std::string detail;         // why, when the verdict is not a plain ok (no commas)
};

// Locate, then test: if the chi^2 of all observations exceeds its threshold
// and every fix without one of them still has dof >= 1, each such fix is
// tested; exactly one passing gives kExcluded, else kInconsistent (quality 0).
// ids name the observations in `detail` (ids.size() == observations.size()).
CheckedFix LocateChecked(const ReceiverModel& model, const std::vector<EmitterObservation>& observations,
                         const std::vector<std::string>& ids, const LocateOptions& options);

}  // namespace vlp::locate
