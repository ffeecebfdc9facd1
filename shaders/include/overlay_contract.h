// The overlay's binding and push constants (renderer/overlay/overlay_pass.cpp, overlay.*).
#ifndef SW_OVERLAY_CONTRACT_H
#define SW_OVERLAY_CONTRACT_H
#include "contract.h"

#define SW_OVERLAY_BINDING_FONT 0 // the font atlas

SW_CONTRACT_BEGIN

SW_STRUCT(OverlayPush) {
    vec4 pixelToClip; // 2 / width, 2 / height, -1, -1
};

SW_CONTRACT_END
#endif
