// Every locomotion backend: one entry each (its folder's header and its place in the
// list). A new backend is a new folder beside these, holding its entry (backend.h), and
// one line here.
#pragma once

#include "backends/backend_registry.h"
#include "backends/mit/mit_backend.h"
#include "backends/mit_ctrl/mit_ctrl_backend.h"
#include "backends/ours/ours_backend.h"

namespace mmc::backends {

using Registry = BackendRegistry<OursBackend,
                                 MitBackend,
                                 MitCtrlBackend>;
using BackendParams = Registry::Params;

}  // namespace mmc::backends
