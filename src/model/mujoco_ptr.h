// Owning handles for MuJoCo's model and data.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

namespace mmc::model {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

inline ModelPtr CopyModel(const mjModel* m) { return ModelPtr(mj_copyModel(nullptr, m)); }
inline DataPtr MakeData(const mjModel* m) { return DataPtr(mj_makeData(m)); }

}  // namespace mmc::model
