#include "particle_system.hpp"

#include <stdexcept>

namespace sw::render {

ParticleSystem::ParticleSystem(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, const TargetFormats& formats,
                               uint32_t capacity, uint32_t framesInFlight, std::string name)
    : pool_(context, capacity), pass_(context, shaders, tier, formats.color, formats.depth, pool_, framesInFlight),
      name_(std::move(name)) {}

void ParticleSystem::declare(FrameState& frame, std::vector<sims::gpu::ParticleEmitter> emitters, float seconds) {
    graph::GraphBuilder& graph = frame.graph;
    declaredIn_ = graph.serial();
    const VkDeviceSize countersSize = sizeof(sims::gpu::ParticleCounters);
    counters_ = graph.importBuffer(name_ + " counters", {pool_.countersBuffer(), countersSize, &countersHistory_});
    deposits_ = graph.importBuffer(name_ + " deposits", {pool_.depositBuffer(), VK_WHOLE_SIZE, &depositsHistory_});
    graph::BufferRef emitterTable = graph.importBuffer(name_ + " emitters", {pool_.emitterBuffer(), VK_WHOLE_SIZE, &emittersHistory_});
    graph::BufferRef instances = graph.importBuffer(name_ + " instances", {pass_.instanceBuffer(), pass_.instances().size(),
                                                                           &pass_.instances().history()});
    graph::PassBuilder step = graph.addPass(name_, graph::PassKind::Compute);
    // The step writes the frame's emitters by a transfer, the simulation and the expand read
    // them; the counters hold the indirect dispatches of the simulation, sort and expand.
    emitterTable = step.write(emitterTable, graph::Use::TransferDestination);
    step.read(emitterTable, graph::Use::StorageRead);
    step.read(counters_, graph::Use::IndirectArguments);
    counters_ = step.write(counters_, graph::Use::StorageReadWrite);
    deposits_ = step.write(deposits_, graph::Use::StorageReadWrite);
    instances = step.write(instances, graph::Use::StorageWrite);
    const ParticleCamera camera = particleCameraFor(frame.view);
    step.record([this, emitters = std::move(emitters), seconds, camera](graph::PassContext& context) {
        pool_.recordStep(context.cmd(), emitters, seconds);
        pass_.recordPrepare(context.cmd(), camera);
    });
    TransparentDraw draw;
    draw.readsDepth = pass_.readsSceneDepth();
    // The counters as the frame leaves them: a blood field clears the deposit count in
    // them after the step, and the draw's arguments are the same either way.
    draw.declare = [this, instances](graph::PassBuilder& pass) {
        pass.read(instances, graph::Use::VertexInput, VK_SHADER_STAGE_VERTEX_BIT);
        pass.read(counters_, graph::Use::IndirectArguments);
    };
    draw.draw = [this, camera](graph::PassContext& context, const SampledDepth& depth) {
        pass_.recordDraw(context.cmd(), context.frameSlot(), camera, depth);
    };
    frame.transparent.push_back(std::move(draw));
}

sims::BloodDepositSource ParticleSystem::takeDeposits(graph::PassBuilder& pass) {
    if (declaredIn_ != pass.graph().serial())
        throw std::logic_error("ParticleSystem::takeDeposits: the particles did not step in this frame");
    pass.read(deposits_, graph::Use::TransferSource);
    pass.read(counters_, graph::Use::TransferSource);
    counters_ = pass.write(counters_, graph::Use::TransferDestination);
    return pool_.depositSource(0);
}

} // namespace sw::render
