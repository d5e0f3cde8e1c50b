// The control layer's own and lower headers: compiles with control's include folders.
#include "control/locomotion/locomotion.h"
#include "model/robot_description.h"
