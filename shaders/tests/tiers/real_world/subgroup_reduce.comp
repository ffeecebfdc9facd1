#version 450
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require
// A sum over a buffer: subgroup reductions, then shared memory, then one atomic.
layout(local_size_x = 256) in;
layout(constant_id = 0) const uint ITEMS_PER_THREAD = 4u;
layout(set = 0, binding = 0, std430) readonly buffer Values { float values[]; };
layout(set = 0, binding = 1, std430) buffer Total { uint total; uint nonZero; };
shared float partial[32];
void main() {
    float sum = 0.0;
    for (uint i = 0u; i < ITEMS_PER_THREAD; ++i) {
        uint at = gl_GlobalInvocationID.x * ITEMS_PER_THREAD + i;
        if (at < uint(values.length())) sum += values[at];
    }
    uvec4 ballot = subgroupBallot(sum != 0.0);
    sum = subgroupAdd(sum);
    if (subgroupElect()) {
        partial[gl_SubgroupID] = sum;
        atomicAdd(nonZero, subgroupBallotBitCount(ballot));
    }
    barrier();
    if (gl_LocalInvocationIndex == 0u) {
        float block = 0.0;
        for (uint s = 0u; s < gl_NumSubgroups; ++s) block += partial[s];
        atomicAdd(total, uint(block));
    }
}
