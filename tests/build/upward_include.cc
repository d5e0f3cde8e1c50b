// The control layer reaching up into the experiment layer: must not compile.
#include "experiment/runner.h"
