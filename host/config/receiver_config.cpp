#include "vlp/config/receiver_config.h"

#include <cmath>
#include <sstream>

#include "vlp/common/error.h"
#include "vlp/common/number_format.h"

namespace vlp::config {
ReceiverFile MakeReceiverFile(const ReceiverToml& toml) {
  const ReceiverParams& p = toml.params;
  ReceiverFile f;
  f.path = toml.path;
  f.params = p;
  if (toml.sample_rate_given) f.sample_rate_hz = p.sample_rate_hz;
  f.window_samples = p.window_samples;
  f.method = p.method;
  f.estimator = p.estimator;
  f.length_x_mm = p.psd_x_nm / 1e6;
  f.length_y_mm = p.psd_y_nm / 1e6;
  for (size_t k = 0; k < p.num_emitters; ++k) f.emitters.push_back({p.emitter[k].id, FrequencyHz(p.emitter[k])});
  return f;
}

ReceiverFile ParseReceiverConfig(const std::string& text, const std::string& name) {
  return MakeReceiverFile(ParseReceiverToml(text, name));
}

ReceiverFile LoadReceiverConfig(const std::string& path) { return MakeReceiverFile(LoadReceiverToml(path)); }

ReceiverConfig BuildReceiverConfig(const ReceiverFile& f, double fs) {
  if (f.sample_rate_hz && *f.sample_rate_hz != fs)
    throw Error(f.path, "sample_rate_hz = " + NumberForMessage(*f.sample_rate_hz) + " does not match the capture's " +
                            NumberForMessage(fs) + " Hz");
  if (!(fs >= 1 && fs <= 4294967295.0 && fs == std::floor(fs)))
    throw Error(f.path, "the capture's sample rate " + NumberForMessage(fs) + " Hz is not a whole number of Hz (receiver.toml's unit)");
  ReceiverParams p = f.params;
  p.sample_rate_hz = static_cast<uint32_t>(fs);
  CheckParams(p, f.path);
  return ToReceiverConfig(p);
}

}  // namespace vlp::config
