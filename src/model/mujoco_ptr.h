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

// A component's own mjData on a model it does not own: copying it copies the data, so a
// component holding one clones by copy.
class ScratchData {
 public:
  explicit ScratchData(const mjModel* m) : m_(m), d_(MakeData(m)) {}
  ScratchData(const ScratchData& o) : m_(o.m_), d_(mj_copyData(nullptr, o.m_, o.d_.get())) {}
  ScratchData& operator=(const ScratchData& o) {
    if (this != &o) *this = ScratchData(o);
    return *this;
  }
  ScratchData(ScratchData&&) = default;
  ScratchData& operator=(ScratchData&&) = default;

  mjData* get() const { return d_.get(); }
  mjData* operator->() const { return d_.get(); }

 private:
  const mjModel* m_;
  DataPtr d_;
};

}  // namespace mmc::model
