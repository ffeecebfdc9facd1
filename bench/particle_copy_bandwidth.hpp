#pragma once
// The device's own buffer-to-buffer copy rate: the yardstick for bandwidth_fraction.
#include <cstdint>

namespace sw::vk { class Context; }

namespace sw::bench {

// Bytes read plus bytes written per second by vkCmdCopyBuffer of `bytes` device-local
// bytes, timed with the device's timestamps.
double copyBytesPerSecond(vk::Context& context, uint64_t bytes);

} // namespace sw::bench
