// The summary's figures of a window's whole attitude (common/stats.h), as JSON: every
// key ends in its unit, and a figure with no sample is null.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>

#include "common/stats.h"

namespace mmc {

inline nlohmann::json JsonNumber(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

// Adds to j, for roll and pitch: mean, std, rms, peak_abs, stride_mean and ripple (deg);
// the RMS attitude error (deg) and the number of whole strides.
inline void AddAttitudeJson(const AttitudeStats& a, nlohmann::json* j) {
  const struct {
    const char* axis;
    const RunningStat& all;
    const StrideStat& strides;
  } axes[] = {{"pitch", a.pitch(), a.pitch_strides()}, {"roll", a.roll(), a.roll_strides()}};
  for (const auto& x : axes) {
    const std::string n = x.axis;
    (*j)["mean_" + n + "_deg"] = JsonNumber(x.all.mean());
    (*j)["std_" + n + "_deg"] = JsonNumber(x.all.stddev());
    (*j)["rms_" + n + "_deg"] = JsonNumber(x.all.rms());
    (*j)["peak_abs_" + n + "_deg"] = JsonNumber(x.all.peak_abs());
    (*j)["stride_mean_" + n + "_deg"] = JsonNumber(x.strides.mean());
    (*j)["ripple_" + n + "_deg"] = JsonNumber(x.strides.ripple());
  }
  (*j)["rms_attitude_deg"] = JsonNumber(a.rms_attitude());
  (*j)["strides"] = a.pitch_strides().strides();
}

}  // namespace mmc
