// The firmware's FrontendCost: the modelled cycles are the task model's (sw/frontend_cost.cpp
// takes them from the parameters); on the core the front end's time is the instructions it
// executes, and BareMetalBus::compute ignores them.
#include "sw/frame_task.hpp"

orbvp::sw::FrontendCost::FrontendCost() : cycles_per_feature(0), cycles_per_distance(0) {}
