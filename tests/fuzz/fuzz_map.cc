// Fuzzes the motor map file loader with arbitrary bytes. A bad file must end as a
// std::runtime_error naming it; a file that loads must give a usable map.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "motormap/motor_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    mmc::motormap::MotorMap m =
        mmc::motormap::MotorMap::Parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz.bin");
    const mmc::motormap::MotorMap::Vector x = mmc::motormap::MotorMap::Vector::Zero(m.params().n_in);
    mmc::motormap::MotorMap::Vector out(m.params().n_out);
    m.Lookup(x, out);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
