// The composite pass's push constants (renderer/passes/post/composite_pass.cpp): CompositePush, shared.
#include "post_contracts.h"
layout(push_constant, std430) uniform CompositeBlock { CompositePush post; };
