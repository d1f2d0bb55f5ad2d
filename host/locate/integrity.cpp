#include "vlp/locate/integrity.h"

#include <boost/math/distributions/chi_squared.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vlp::locate {
namespace {

std::string Format(const char* format, double a, int dof) {
  char text[96];
  std::snprintf(text, sizeof text, format, a, dof);
  return text;
}

// "chi2 123.4 > 18.47 (dof 3)"
std::string Failed(const Fix& f) {
  char text[96];
  std::snprintf(text, sizeof text, "chi2 %.4g > %.4g (dof %d)", f.chi2, ChiSquaredThreshold(f.dof), f.dof);
  return text;
}

bool Passes(const Fix& f) { return f.dof < 1 || f.chi2 <= ChiSquaredThreshold(f.dof); }

}  // namespace

double ChiSquaredThreshold(int dof, double p_fa) {
  const boost::math::chi_squared_distribution<double> d(dof);
  return boost::math::quantile(boost::math::complement(d, p_fa));
}

double ChiSquaredPValue(double chi2, int dof) {
  if (!(chi2 > 0)) return 1.0;
  if (!std::isfinite(chi2)) return 0.0;
  const boost::math::chi_squared_distribution<double> d(dof);
  return boost::math::cdf(boost::math::complement(d, chi2));
}

int FixQuality(const Fix& fix) {
  if (!fix.ok) return 0;
  double c = 0.5;
  if (fix.dof >= 1) {
    const double p = ChiSquaredPValue(fix.chi2, fix.dof);
    c = p >= kConsistentPValue ? 1.0
        : p <= kFalseAlarmPerFix
            ? 0.0
            : std::log(p / kFalseAlarmPerFix) / std::log(kConsistentPValue / kFalseAlarmPerFix);
  }
  const double g = fix.hdop > 0 ? std::min(1.0, 2.0 / fix.hdop) : 0.0;
  // A fix that passes the test is never 0: 0 means rejected (and "unknown"
  // to MAVLink); p <= P_fa (c = 0) is a rejection.
  const int quality = static_cast<int>(std::lround(100.0 * c * g));
  return c > 0 ? std::max(1, quality) : quality;
}

CheckedFix LocateChecked(const ReceiverModel& model, const std::vector<EmitterObservation>& obs,
                         const std::vector<std::string>& ids, const LocateOptions& options) {
  CheckedFix out;
  out.fix = Locate(model, obs, options);
  if (!out.fix.ok) {
    out.verdict = Verdict::kNoFix;
    out.detail = out.fix.error;
    return out;
  }
  if (Passes(out.fix)) {
    out.verdict = Verdict::kOk;
    out.fix.quality = FixQuality(out.fix);
    if (out.fix.dof == 0) out.detail = "unchecked: no redundancy (dof 0)";
    return out;
  }
  // Leave one out.
  const std::string failed = Failed(out.fix);
  std::vector<size_t> passing;
  Fix best;
  int subset_dof = -1;
  for (size_t i = 0; i < obs.size(); ++i) {
    std::vector<EmitterObservation> subset = obs;
    subset.erase(subset.begin() + static_cast<long>(i));
    const Fix f = Locate(model, subset, options);
    if (!f.ok) continue;
    subset_dof = f.dof;
    if (f.dof < 1) break;  // every subset has the same layout: none can be tested
    if (Passes(f)) {
      passing.push_back(i);
      best = f;
    }
  }
  if (passing.size() == 1) {
    out.verdict = Verdict::kExcluded;
    out.excluded = passing;
    out.detail = "emitter " + ids[passing[0]] + " excluded: " + failed + " with it; " +
                 Format("chi2 %.4g (dof %d) without it", best.chi2, best.dof);
    out.fix = best;
    out.fix.quality = FixQuality(out.fix);
    return out;
  }
  out.verdict = Verdict::kInconsistent;
  out.fix.quality = 0;
  if (subset_dof == 0) {
    out.detail = failed + "; too few emitters to exclude one (dof 0 without one)";
  } else if (passing.empty()) {
    out.detail = failed + "; no single emitter explains it";
  } else {
    std::string which;
    for (size_t i : passing) which += (which.empty() ? "" : " ") + ids[i];
    out.detail = failed + "; " + std::to_string(passing.size()) + " emitters could each explain it (" + which + ")";
  }
  return out;
}

}  // namespace vlp::locate
