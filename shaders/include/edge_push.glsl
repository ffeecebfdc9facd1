// The edge pass's push constants (renderer/passes/post/edge_pass.cpp): EdgePush, shared.
#include "post_contracts.h"
layout(push_constant, std430) uniform EdgeBlock { EdgePush post; };
