// The glow passes' push constants (renderer/passes/post/glow_pass.cpp): GlowPush, shared.
#include "post_contracts.h"
layout(push_constant, std430) uniform GlowBlock { GlowPush glow; };
