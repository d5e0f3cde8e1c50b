// Must not compile: a number declared without its unit (common/units.h).
#include "common/config.h"

struct Gains {
  double kp = 1.0;
  template <class V>
  void Visit(V& v) {
    v("kp", kp, mmc::Range{0.0, 10.0});
  }
};

void Check() { mmc::CheckParams(Gains{}, "gains"); }
