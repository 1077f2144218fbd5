#include "engine/graph/execute.h"

#include "engine/graph/compile.h"
#include "engine/graph/structure.h"
#include "engine/vk/debug.h"
#include "engine/vk/descriptors.h"
#include "engine/vk/fault_injection.h"

#include <algorithm>
#include <exception>
#include <set>

namespace phantom::graph {
namespace {

constexpr uint64_t kWaitSliceNs = 100'000'000;    // the watcher re-checks for shutdown this often
// A frame that takes longer is a hung GPU. A software rasterizer's first frame under validation,
// which compiles every pipeline, took over 20 s on a 2-core machine shared with builds.
constexpr uint64_t kFrameTimeoutNs = 60'000'000'000;

uint8_t capsOf(VkQueueFlags flags) {
    uint8_t caps = 0;
    if (flags & VK_QUEUE_GRAPHICS_BIT) caps |= kQueueGraphics;
    if (flags & VK_QUEUE_COMPUTE_BIT) caps |= kQueueCompute;
    if (flags & VK_QUEUE_TRANSFER_BIT) caps |= kQueueTransfer;
    return caps;
}

// Runs `onUnwind` when the scope is left by an exception.
template <class F>
class OnUnwind {
public:
    explicit OnUnwind(F onUnwind) : onUnwind_(std::move(onUnwind)) {}
    ~OnUnwind() {
        if (std::uncaught_exceptions() > exceptions_) onUnwind_();
    }
    OnUnwind(const OnUnwind&) = delete;
    OnUnwind& operator=(const OnUnwind&) = delete;

private:
    F onUnwind_;
    int exceptions_ = std::uncaught_exceptions();
};

// A lane's batch by its passes, for an error that happened while submitting or waiting for it.
std::string batchText(const CompiledGraph& compiled, const Batch& batch) {
    std::string text = "the " + std::string(laneName(batch.lane)) + " lane's batch of pass";
    text += batch.passes.size() == 1 ? " " : "es ";
    for (size_t i = 0; i < batch.passes.size(); ++i) {
        text += (i > 0 ? ", '" : "'") + compiled.passes[batch.passes[i]].name + "'";
    }
    return text;
}

vk::ImageInfo imageInfoOf(const ResourceDecl& decl, const CompiledResource& res) {
    vk::ImageInfo info;
    info.format = decl.image.format;
    info.width = decl.image.width;
    info.height = decl.image.height;
    info.layers = res.layers;
    info.mipLevels = decl.image.mipLevels;
    info.usage = res.imageUsage;
    if (res.sharing == Sharing::Concurrent) info.concurrentFamilies = res.families;
    return info;
}

vk::BufferInfo bufferInfoOf(const ResourceDecl& decl, const CompiledResource& res) {
    vk::BufferInfo info;
    info.size = decl.buffer.size;
    info.usage = res.bufferUsage;
    if (res.sharing == Sharing::Concurrent) info.concurrentFamilies = res.families;
    return info;
}

uint32_t deviceLocalTypeBits(const VkPhysicalDeviceMemoryProperties& memory) {
    uint32_t bits = 0;
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
        if (memory.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) bits |= 1u << i;
    }
    return bits;
}

bool isAttachment(Access access) {
    return access == Access::ColorAttachment || access == Access::DepthStencilAttachment ||
           access == Access::DepthReadStencilWrite || access == Access::DepthRead;
}

VkAttachmentLoadOp loadOpOf(LoadOp load) {
    switch (load) {
        case LoadOp::Load: return VK_ATTACHMENT_LOAD_OP_LOAD;
        case LoadOp::Clear: return VK_ATTACHMENT_LOAD_OP_CLEAR;
        case LoadOp::DontCare: return VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    }
    return VK_ATTACHMENT_LOAD_OP_LOAD;
}

}  // namespace

DeviceDesc describeDevice(const vk::Context& context, const GraphDecl& graph) {
    DeviceDesc desc;
    desc.name = context.deviceName();
    for (const vk::QueueFamily& family : context.queueFamilies()) {
        desc.families.push_back({capsOf(family.flags), family.queueCount, family.timestampValidBits});
    }
    std::set<VkFormat> formats;
    for (const ResourceDecl& decl : graph.resources) {
        if (decl.kind == ResourceKind::Image) formats.insert(decl.image.format);
    }
    for (VkFormat format : formats) {
        VkFormatProperties3 props3{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_3};
        VkFormatProperties2 props{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_2, &props3, {}};
        vkGetPhysicalDeviceFormatProperties2(context.physicalDevice(), format, &props);
        desc.optimalFormatFeatures[format] = props3.optimalTilingFeatures;
    }
    desc.maxImageDimension2D = context.properties().limits.maxImageDimension2D;
    VkPhysicalDeviceMultiviewProperties multiview{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MULTIVIEW_PROPERTIES};
    VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &multiview, {}};
    vkGetPhysicalDeviceProperties2(context.physicalDevice(), &props2);
    desc.maxMultiviewViewCount = multiview.maxMultiviewViewCount;

    const VkDevice device = context.device();
    const VkDeviceSize granularity = context.properties().limits.bufferImageGranularity;
    const uint32_t deviceLocal = deviceLocalTypeBits(context.memoryProperties());
    desc.memoryRequirements = [device, granularity, deviceLocal](const TransientQuery& query) {
        VkMemoryRequirements2 req{VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
        CompiledResource res;
        res.layers = query.layers;
        res.imageUsage = query.imageUsage;
        res.bufferUsage = query.bufferUsage;
        if (!query.concurrentFamilies->empty()) {
            res.sharing = Sharing::Concurrent;
            res.families = *query.concurrentFamilies;
        }
        if (query.decl->kind == ResourceKind::Image) {
            VkImageCreateInfo create = vk::imageCreateInfo(imageInfoOf(*query.decl, res));
            VkDeviceImageMemoryRequirements info{VK_STRUCTURE_TYPE_DEVICE_IMAGE_MEMORY_REQUIREMENTS};
            info.pCreateInfo = &create;
            vkGetDeviceImageMemoryRequirements(device, &info, &req);
        } else {
            VkBufferCreateInfo create = vk::bufferCreateInfo(bufferInfoOf(*query.decl, res));
            VkDeviceBufferMemoryRequirements info{VK_STRUCTURE_TYPE_DEVICE_BUFFER_MEMORY_REQUIREMENTS};
            info.pCreateInfo = &create;
            vkGetDeviceBufferMemoryRequirements(device, &info, &req);
        }
        // Linear and optimal resources share heaps, so every placement honours the granularity.
        uint32_t bits = req.memoryRequirements.memoryTypeBits & deviceLocal;
        return MemoryRequirements{req.memoryRequirements.size,
                                  std::max(req.memoryRequirements.alignment, granularity),
                                  bits ? bits : req.memoryRequirements.memoryTypeBits};
    };
    return desc;
}

struct Executor::Slot {
    VkDevice device = VK_NULL_HANDLE;
    std::array<VkCommandPool, kLaneCount> pools{};
    std::vector<VkCommandBuffer> batchCommands;
    std::optional<vk::DescriptorArena> descriptors;  // the set path's sets, reset with the command pools
    std::vector<vk::DeviceMemory> heaps;
    std::vector<std::optional<vk::Image>> images;
    std::vector<std::optional<vk::Buffer>> buffers;
    std::vector<PassContext::Bound> bound;
    std::vector<bool> importBound;
    vk::TimestampPool timestamps;
    std::vector<bool> timestampWritten;
    std::array<uint64_t, kLaneCount> signalled{};
    bool inFlight = false;
    // A frame a Vulkan error cut short: some batches went to the GPU and are waited for, but its
    // timestamps and timing are not read (passes it recorded may never have been submitted).
    bool partial = false;
    uint64_t frameIndex = 0;
    std::chrono::steady_clock::time_point submitted;

    ~Slot() {
        images.clear();
        buffers.clear();
        for (VkCommandPool pool : pools) {
            if (pool) vkDestroyCommandPool(device, pool, nullptr);
        }
    }
};

Executor::Executor(vk::Context& context, uint32_t framesInFlight) : context_(context) {
    if (framesInFlight < 2) throw std::invalid_argument("the executor needs at least 2 frames in flight");
    slots_.resize(framesInFlight);
    for (size_t lane = 0; lane < kLaneCount; ++lane) {
        VkSemaphoreTypeCreateInfo type{VK_STRUCTURE_TYPE_SEMAPHORE_TYPE_CREATE_INFO};
        type.semaphoreType = VK_SEMAPHORE_TYPE_TIMELINE;
        VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO, &type, 0};
        PHANTOM_VK(vkCreateSemaphore(context_.device(), &info, nullptr, &timelines_[lane]));
        vk::setName(context_, VK_OBJECT_TYPE_SEMAPHORE, timelines_[lane],
                    "timeline." + std::string(laneName(static_cast<Lane>(lane))));
    }
    watcher_ = std::thread([this] { watch(); });
}

Executor::~Executor() {
    try {
        finish();
    } catch (const std::exception&) {
        // A lost device cannot be waited for; resources are destroyed regardless.
    }
    {
        std::lock_guard lock(watchMutex_);
        stopWatching_ = true;
    }
    watchWake_.notify_all();
    watcher_.join();
    slots_.clear();
    for (VkSemaphore semaphore : timelines_) vkDestroySemaphore(context_.device(), semaphore, nullptr);
}

void Executor::setGraph(GraphDecl graph) {
    finish();
    takeTimings();
    DeviceDesc device = describeDevice(context_, graph);
    compiled_ = compile(graph, device);
    ++compileCount_;
    graph_ = std::move(graph);
    for (uint32_t i = 0; i < slots_.size(); ++i) {
        slots_[i] = std::make_unique<Slot>();
        createSlot(*slots_[i], i);
    }
}

bool Executor::updateGraph(GraphDecl graph) {
    if (!sameStructure(graph_, graph)) {
        setGraph(std::move(graph));
        return true;
    }
    graph_ = std::move(graph);
    return false;
}

void Executor::createSlot(Slot& slot, uint32_t index) {
    ++slotAllocations_;
    const std::string suffix = "#" + std::to_string(index);
    slot.device = context_.device();
    for (size_t lane = 0; lane < kLaneCount; ++lane) {
        VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        info.queueFamilyIndex = compiled_.lanes[lane].family;
        PHANTOM_VK(vkCreateCommandPool(context_.device(), &info, nullptr, &slot.pools[lane]));
        vk::setName(context_, VK_OBJECT_TYPE_COMMAND_POOL, slot.pools[lane],
                    "commands." + std::string(laneName(static_cast<Lane>(lane))) + suffix);
    }
    for (size_t b = 0; b < compiled_.batches.size(); ++b) {
        const Batch& batch = compiled_.batches[b];
        VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        info.commandPool = slot.pools[static_cast<size_t>(batch.lane)];
        info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        info.commandBufferCount = 1;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        PHANTOM_VK(vkAllocateCommandBuffers(context_.device(), &info, &cmd));
        vk::setName(context_, VK_OBJECT_TYPE_COMMAND_BUFFER, cmd,
                    "batch." + std::string(laneName(batch.lane)) + std::to_string(batch.value) + suffix);
        slot.batchCommands.push_back(cmd);
    }
    slot.descriptors.emplace(context_, "descriptors" + suffix);
    for (size_t h = 0; h < compiled_.heaps.size(); ++h) {
        const Heap& heap = compiled_.heaps[h];
        uint32_t type = vk::findMemoryType(context_.memoryProperties(), heap.memoryTypeBits, 0,
                                           VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        slot.heaps.emplace_back(context_, heap.size, type, "transient-heap" + std::to_string(h) + suffix);
    }
    const size_t count = compiled_.resources.size();
    slot.images.resize(count);
    slot.buffers.resize(count);
    slot.bound.resize(count);
    slot.importBound.assign(count, false);
    for (size_t r = 0; r < count; ++r) {
        const CompiledResource& res = compiled_.resources[r];
        const ResourceDecl& decl = graph_.resources[r];
        if (!res.transient || !res.used) continue;
        VkDeviceMemory memory = slot.heaps[res.heap].handle();
        if (decl.kind == ResourceKind::Image) {
            slot.images[r].emplace(context_, imageInfoOf(decl, res), res.name + suffix, memory, res.offset);
            slot.bound[r] = {slot.images[r]->handle(), slot.images[r]->view(), VK_NULL_HANDLE, slot.images[r]->info()};
        } else {
            slot.buffers[r].emplace(context_, bufferInfoOf(decl, res), res.name + suffix, memory, res.offset);
            slot.bound[r].buffer = slot.buffers[r]->handle();
        }
    }
    slot.timestamps = vk::TimestampPool(context_, static_cast<uint32_t>(std::max<size_t>(1, compiled_.passes.size())),
                                        "timestamps" + suffix);
    slot.timestampWritten.assign(compiled_.passes.size(), false);
}

uint32_t Executor::beginFrame() {
    if (slots_.empty() || !slots_.front()) throw std::logic_error("beginFrame() before setGraph()");
    currentSlot_ = static_cast<uint32_t>(frameIndex_ % slots_.size());
    Slot& slot = *slots_[currentSlot_];
    retire(slot);
    for (VkCommandPool pool : slot.pools) PHANTOM_VK(vkResetCommandPool(context_.device(), pool, 0));
    slot.descriptors->reset();
    std::fill(slot.importBound.begin(), slot.importBound.end(), false);
    frameOpen_ = true;
    return currentSlot_;
}

void Executor::retire(Slot& slot) {
    if (!slot.inFlight) return;
    VkSemaphoreWaitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_WAIT_INFO};
    wait.semaphoreCount = static_cast<uint32_t>(kLaneCount);
    wait.pSemaphores = timelines_.data();
    wait.pValues = slot.signalled.data();
    const std::optional<VkResult> injected = vk::injectedFault(vk::FaultSite::Wait, slot.frameIndex, "");
    VkResult result = injected ? *injected : vkWaitSemaphores(context_.device(), &wait, kFrameTimeoutNs);
    auto where = [&] {
        return "waiting for frame " + std::to_string(slot.frameIndex) + " to complete (the GPU does not say which of its "
               "passes failed; the frame's last is '" + (compiled_.passes.empty() ? std::string() : compiled_.passes.back().name) + "')";
    };
    if (result == VK_TIMEOUT) {
        throw vk::DeviceLost(where() + ": it did not complete within " + std::to_string(kFrameTimeoutNs / 1'000'000'000) + " s",
                             VK_ERROR_DEVICE_LOST);
    }
    try {
        vk::check(result, "vkWaitSemaphores");
    } catch (const vk::Error& error) {
        vk::rethrowWhere(error, where());
    }
    if (slot.partial) {
        std::fill(slot.timestampWritten.begin(), slot.timestampWritten.end(), false);
        slot.partial = false;
        slot.inFlight = false;
        return;
    }
    FrameTiming timing;
    timing.frameIndex = slot.frameIndex;
    timing.submitted = slot.submitted;
    timing.passGpuMs = slot.timestamps.collectAndReset(slot.timestampWritten);
    timing.passGpuMs.resize(compiled_.passes.size());
    std::fill(slot.timestampWritten.begin(), slot.timestampWritten.end(), false);
    {
        std::unique_lock lock(watchMutex_);
        watchWake_.wait(lock, [&] { return completedAt_.count(slot.frameIndex) > 0; });
        timing.completed = completedAt_[slot.frameIndex];
        completedAt_.erase(slot.frameIndex);
    }
    timings_.push_back(std::move(timing));
    slot.inFlight = false;
}

void Executor::bindImage(uint32_t resource, const ImportedImage& image) {
    Slot& slot = *slots_[currentSlot_];
    if (resource >= graph_.resources.size() || !graph_.resources[resource].import) {
        throw std::invalid_argument("bindImage: resource #" + std::to_string(resource) + " is not an import");
    }
    slot.bound[resource] = {image.image, image.view, VK_NULL_HANDLE, image.info};
    slot.importBound[resource] = true;
}

void Executor::bindBuffer(uint32_t resource, VkBuffer buffer) {
    Slot& slot = *slots_[currentSlot_];
    if (resource >= graph_.resources.size() || !graph_.resources[resource].import) {
        throw std::invalid_argument("bindBuffer: resource #" + std::to_string(resource) + " is not an import");
    }
    slot.bound[resource].buffer = buffer;
    slot.importBound[resource] = true;
}

void Executor::recordPass(Slot& slot, VkCommandBuffer cmd, uint32_t passIndex) {
    const CompiledPass& compiled = compiled_.passes[passIndex];
    const PassDecl& decl = graph_.passes[compiled.decl];
    vk::ScopedLabel label(context_, cmd, compiled.name);
    const bool timed = compiled_.lanes[static_cast<size_t>(compiled.lane)].timestamps;
    if (timed) slot.timestamps.writeBegin(cmd, passIndex);

    auto emit = [&](const Barriers& barriers) {
        if (barriers.empty()) return;
        std::vector<VkImageMemoryBarrier2> images;
        for (const ImageBarrier& b : barriers.images) {
            const PassContext::Bound& bound = slot.bound[b.resource];
            VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
            barrier.srcStageMask = b.srcStages;
            barrier.srcAccessMask = b.srcAccess;
            barrier.dstStageMask = b.dstStages;
            barrier.dstAccessMask = b.dstAccess;
            barrier.oldLayout = b.oldLayout;
            barrier.newLayout = b.newLayout;
            barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
            barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
            barrier.image = bound.image;
            barrier.subresourceRange = {vk::aspectsOf(bound.info.format), 0, bound.info.mipLevels, 0,
                                        bound.info.layers};
            images.push_back(barrier);
        }
        VkMemoryBarrier2 memory{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        memory.srcStageMask = barriers.memory.srcStages;
        memory.srcAccessMask = barriers.memory.srcAccess;
        memory.dstStageMask = barriers.memory.dstStages;
        memory.dstAccessMask = barriers.memory.dstAccess;
        VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dependency.memoryBarrierCount = barriers.memory.empty() ? 0 : 1;
        dependency.pMemoryBarriers = &memory;
        dependency.imageMemoryBarrierCount = static_cast<uint32_t>(images.size());
        dependency.pImageMemoryBarriers = images.data();
        vkCmdPipelineBarrier2(cmd, &dependency);
    };
    emit(compiled.before);

    PassContext ctx(decl, graph_.resources, slot.bound);
    ctx.cmd = cmd;
    ctx.context = &context_;
    ctx.frameIndex = frameIndex_;
    ctx.slot = currentSlot_;
    ctx.viewCount = compiled_.viewCount;

    std::vector<VkRenderingAttachmentInfo> colors;
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    VkRenderingAttachmentInfo stencil{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    bool hasDepth = false, hasStencil = false, perView = false;
    for (const ResourceUse& use : decl.uses) {
        if (!isAttachment(use.access)) continue;
        const PassContext::Bound& bound = slot.bound[use.resource];
        ctx.renderArea = {bound.info.width, bound.info.height};
        perView = perView || graph_.resources[use.resource].image.perView;
        VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        attachment.imageView = bound.view;
        attachment.imageLayout = accessInfo(use.access).layout;
        attachment.loadOp = loadOpOf(use.load);
        attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        if (use.access == Access::ColorAttachment) {
            std::copy(std::begin(use.clear.color), std::end(use.clear.color), attachment.clearValue.color.float32);
            colors.push_back(attachment);
            continue;
        }
        attachment.clearValue.depthStencil = {use.clear.depthStencil.depth, use.clear.depthStencil.stencil};
        const VkImageAspectFlags aspects = vk::aspectsOf(bound.info.format);
        VkRenderingAttachmentInfo depthPart = attachment;
        if (use.access == Access::DepthReadStencilWrite || use.access == Access::DepthRead) {
            depthPart.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;  // the load op applies to the stencil
            depthPart.storeOp = use.access == Access::DepthRead ? VK_ATTACHMENT_STORE_OP_NONE
                                                                : VK_ATTACHMENT_STORE_OP_STORE;
        }
        if (aspects & VK_IMAGE_ASPECT_DEPTH_BIT) {
            depth = depthPart;
            hasDepth = true;
        }
        if (aspects & VK_IMAGE_ASPECT_STENCIL_BIT) {
            stencil = attachment;
            if (use.access == Access::DepthRead) {
                stencil.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
                stencil.storeOp = VK_ATTACHMENT_STORE_OP_NONE;
            }
            hasStencil = true;
        }
    }
    const bool rendering = !colors.empty() || hasDepth || hasStencil;
    const uint32_t viewMask = rendering && perView && compiled_.viewCount > 1 ? (1u << compiled_.viewCount) - 1 : 0;
    std::vector<uint32_t> renderingMasks{viewMask};
    if (viewMask != 0 && context_.multiviewOneViewAtATime()) {
        renderingMasks.clear();
        for (uint32_t view = 0; view < compiled_.viewCount; ++view) renderingMasks.push_back(1u << view);
    }
    for (const uint32_t renderingMask : renderingMasks) {
        ctx.viewMask = renderingMask;
        if (rendering) {
            VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
            info.renderArea = {{0, 0}, ctx.renderArea};
            info.layerCount = 1;  // ignored with a view mask: multiview draws every view
            info.viewMask = renderingMask;
            info.colorAttachmentCount = static_cast<uint32_t>(colors.size());
            info.pColorAttachments = colors.data();
            info.pDepthAttachment = hasDepth ? &depth : nullptr;
            info.pStencilAttachment = hasStencil ? &stencil : nullptr;
            vkCmdBeginRendering(cmd, &info);
            VkViewport viewport{0, 0, static_cast<float>(ctx.renderArea.width),
                                static_cast<float>(ctx.renderArea.height), 0, 1};
            VkRect2D scissor{{0, 0}, ctx.renderArea};
            vkCmdSetViewport(cmd, 0, 1, &viewport);
            vkCmdSetScissor(cmd, 0, 1, &scissor);
        }
        try {
            if (const std::optional<VkResult> injected = vk::injectedFault(vk::FaultSite::Record, frameIndex_, compiled.name)) {
                vk::check(*injected, "recording");
            }
            if (decl.record) decl.record(ctx);
        } catch (const vk::Error& error) {
            vk::rethrowWhere(error, "recording pass '" + compiled.name + "' of frame " + std::to_string(frameIndex_));
        }
        if (rendering) vkCmdEndRendering(cmd);
    }

    emit(compiled.after);
    if (timed) {
        slot.timestamps.writeEnd(cmd, passIndex);
        slot.timestampWritten[passIndex] = true;
    }
}

void Executor::submitFrame(const std::function<void()>& beforeSubmit) {
    if (!frameOpen_) throw std::logic_error("submitFrame() without beginFrame()");
    Slot& slot = *slots_[currentSlot_];
    for (uint32_t r = 0; r < compiled_.resources.size(); ++r) {
        if (compiled_.resources[r].used && !compiled_.resources[r].transient && !slot.importBound[r]) {
            throw std::logic_error("imported resource '" + compiled_.resources[r].name + "' is not bound for frame " +
                                   std::to_string(frameIndex_));
        }
    }
    const std::array<uint64_t, kLaneCount> base = laneValue_;
    slot.submitted = std::chrono::steady_clock::now();
    // A frame an error cuts short: what was submitted still runs on the GPU, and finish() waits
    // for it before the slot's resources may go.
    const OnUnwind partial{[&] {
        slot.signalled = laneValue_;
        slot.inFlight = slot.partial = true;
        slot.frameIndex = frameIndex_;
    }};
    for (size_t b = 0; b < compiled_.batches.size(); ++b) {
        const Batch& batch = compiled_.batches[b];
        VkCommandBuffer cmd = slot.batchCommands[b];
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        PHANTOM_VK(vkBeginCommandBuffer(cmd, &begin));
        {
            vk::ScopedDescriptorArena attach(context_, cmd, *slot.descriptors);
            for (uint32_t passIndex : batch.passes) recordPass(slot, cmd, passIndex);
        }
        try {
            vk::check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
        } catch (const vk::Error& error) {
            vk::rethrowWhere(error, "recording " + batchText(compiled_, batch) + " of frame " + std::to_string(frameIndex_));
        }
    }
    if (beforeSubmit) beforeSubmit();
    for (size_t b = 0; b < compiled_.batches.size(); ++b) {
        const Batch& batch = compiled_.batches[b];
        VkCommandBuffer cmd = slot.batchCommands[b];
        std::vector<VkSemaphoreSubmitInfo> waits;
        for (const SemaphoreWait& wait : batch.waits) {
            VkSemaphoreSubmitInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
            info.semaphore = timelines_[static_cast<size_t>(wait.lane)];
            info.value = base[static_cast<size_t>(wait.lane)] + wait.value;
            info.stageMask = wait.stages;
            waits.push_back(info);
        }
        const size_t lane = static_cast<size_t>(batch.lane);
        VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
        signal.semaphore = timelines_[lane];
        signal.value = base[lane] + batch.value;
        signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        VkCommandBufferSubmitInfo command{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        command.commandBuffer = cmd;
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.waitSemaphoreInfoCount = static_cast<uint32_t>(waits.size());
        submit.pWaitSemaphoreInfos = waits.data();
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &command;
        submit.signalSemaphoreInfoCount = 1;
        submit.pSignalSemaphoreInfos = &signal;
        const LaneQueue& queue = compiled_.lanes[lane];
        std::optional<VkResult> injected;
        for (size_t i = 0; i < batch.passes.size() && !injected; ++i) {
            injected = vk::injectedFault(vk::FaultSite::Submit, frameIndex_, compiled_.passes[batch.passes[i]].name);
        }
        try {
            vk::check(injected ? *injected : vkQueueSubmit2(context_.queue(queue.family, queue.queueIndex), 1, &submit, VK_NULL_HANDLE),
                      "vkQueueSubmit2");
        } catch (const vk::Error& error) {
            vk::rethrowWhere(error, "submitting " + batchText(compiled_, batch) + " of frame " + std::to_string(frameIndex_));
        }
        laneValue_[lane] = signal.value;
    }
    slot.signalled = laneValue_;
    slot.inFlight = true;
    slot.frameIndex = frameIndex_;
    {
        std::lock_guard lock(watchMutex_);
        watchQueue_.push_back({frameIndex_, laneValue_});
    }
    watchWake_.notify_all();
    frameOpen_ = false;
    ++frameIndex_;
}

void Executor::finish() {
    for (std::unique_ptr<Slot>& slot : slots_) {
        if (slot) retire(*slot);
    }
}

std::vector<FrameTiming> Executor::takeTimings() {
    std::vector<FrameTiming> taken = std::move(timings_);
    timings_.clear();
    std::sort(taken.begin(), taken.end(),
              [](const FrameTiming& a, const FrameTiming& b) { return a.frameIndex < b.frameIndex; });
    return taken;
}

VkDeviceSize Executor::transientBytesPerSlot() const {
    VkDeviceSize total = 0;
    for (const Heap& heap : compiled_.heaps) total += heap.size;
    return total;
}

void Executor::watch() {
    while (true) {
        Pending pending;
        {
            std::unique_lock lock(watchMutex_);
            watchWake_.wait(lock, [&] { return stopWatching_ || !watchQueue_.empty(); });
            if (watchQueue_.empty()) return;
            pending = watchQueue_.front();
        }
        VkSemaphoreWaitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_WAIT_INFO};
        wait.semaphoreCount = static_cast<uint32_t>(kLaneCount);
        wait.pSemaphores = timelines_.data();
        wait.pValues = pending.values.data();
        VkResult result = vkWaitSemaphores(context_.device(), &wait, kWaitSliceNs);
        std::lock_guard lock(watchMutex_);
        if (result == VK_SUCCESS || stopWatching_ || result != VK_TIMEOUT) {
            // On failure (a lost device) the stamp still unblocks retire(), which reports the error.
            completedAt_[pending.frameIndex] = std::chrono::steady_clock::now();
            watchQueue_.pop_front();
            watchWake_.notify_all();
        }
    }
}

}  // namespace phantom::graph
