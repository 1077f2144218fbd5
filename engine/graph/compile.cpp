#include "engine/graph/compile.h"

#include "engine/graph/memory_plan.h"

#include <algorithm>
#include <functional>
#include <map>
#include <memory_resource>
#include <optional>
#include <span>
#include <string_view>

namespace phantom::graph {

std::string_view laneName(Lane lane) {
    switch (lane) {
        case Lane::Graphics: return "graphics";
        case Lane::AsyncCompute: return "async-compute";
        case Lane::Transfer: return "transfer";
    }
    return "?";
}

namespace {

constexpr VkAccessFlags2 kWriteAccessBits =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

uint8_t queueClassCaps(QueueClass queue) {
    switch (queue) {
        case QueueClass::Graphics: return kQueueGraphics | kQueueCompute | kQueueTransfer;
        case QueueClass::Compute: return kQueueCompute | kQueueTransfer;
        case QueueClass::Transfer: return kQueueTransfer;
    }
    return 0;
}

// Graphics and compute families can always do transfers, even where they do not say so.
uint8_t familyCaps(const QueueFamilyDesc& family) {
    uint8_t caps = family.caps;
    if (caps & (kQueueGraphics | kQueueCompute)) caps |= kQueueTransfer;
    return caps;
}

Lane laneOf(const PassDecl& pass) {
    if (!pass.async) return Lane::Graphics;
    switch (pass.queue) {
        case QueueClass::Compute: return Lane::AsyncCompute;
        case QueueClass::Transfer: return Lane::Transfer;
        case QueueClass::Graphics: return Lane::Graphics;
    }
    return Lane::Graphics;
}

VkFormatFeatureFlags2 requiredFormatFeature(Access access) {
    switch (access) {
        case Access::ColorAttachment: return VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BIT;
        case Access::DepthStencilAttachment:
        case Access::DepthReadStencilWrite:
        case Access::DepthRead: return VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT;
        case Access::SampledFragment:
        case Access::SampledVertex:
        case Access::SampledCompute: return VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT;
        case Access::StorageReadCompute:
        case Access::StorageReadGraphics:
        case Access::StorageWriteCompute:
        case Access::StorageReadWriteCompute: return VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT;
        case Access::TransferSrc: return VK_FORMAT_FEATURE_2_TRANSFER_SRC_BIT;
        case Access::TransferDst: return VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT;
        default: return 0;
    }
}

// One pass's combined use of one resource (a pass may name a resource more than once, for
// example a buffer bound as vertex and as index buffer).
struct MergedUse {
    uint32_t resource = 0;
    uint32_t version = 0;
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 access = 0;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool writes = false;
    bool discardsPrevious = false;  // a clearing or don't-care attachment write
};

struct AccessRecord {
    bool external = false;  // the import's initial state: ordered by the importer
    Lane lane = Lane::Graphics;
    uint32_t batchValue = 0;
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 access = 0;
};

struct Visible {
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 access = 0;
    uint32_t onlyInBatch = 0;  // 0: valid for every later pass of the lane
};

// The lists live in the workspace's pool: most hold one or two records, and allocating each from
// the heap cost more than the hazard walk itself. A state outlives its compile, so a later compile
// reuses the lists' storage.
struct HazardState {
    explicit HazardState(std::pmr::memory_resource* pool) : writes(pool), reads(pool) {}
    void reset() {
        layout = VK_IMAGE_LAYOUT_UNDEFINED;
        writes.clear();
        reads.clear();
        visible = {};
    }
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    std::pmr::vector<AccessRecord> writes;
    std::pmr::vector<AccessRecord> reads;
    std::array<Visible, kLaneCount> visible{};
};

// Element i of a list refilled on every compile, i at most its size. Elements left from an earlier
// compile are reused as they are, with the storage of their own strings and vectors: the caller
// sets every field.
template <typename T, typename... Args>
T& refill(std::vector<T>& list, size_t i, Args&&... args) {
    if (i == list.size()) list.emplace_back(std::forward<Args>(args)...);
    return list[i];
}

// The first name (in declaration order) that repeats one declared before it, if any. An open-
// addressing table of indices: one allocation for the whole check instead of one per name.
template <typename Decl>
std::optional<std::string> firstRepeatedName(const std::vector<Decl>& decls, std::vector<uint32_t>& table) {
    size_t slots = 16;
    while (slots < 2 * decls.size()) slots *= 2;
    table.assign(slots, ~0u);
    const std::hash<std::string_view> hash;
    for (uint32_t i = 0; i < decls.size(); ++i) {
        for (size_t slot = hash(decls[i].name) & (slots - 1);; slot = (slot + 1) & (slots - 1)) {
            if (table[slot] == ~0u) {
                table[slot] = i;
                break;
            }
            if (decls[table[slot]].name == decls[i].name) return decls[i].name;
        }
    }
    return std::nullopt;
}

std::array<LaneQueue, kLaneCount> assignLanes(const DeviceDesc& device) {
    if (device.families.empty()) throw CompileError("device '" + device.name + "' has no queue families");
    auto timestamps = [&](uint32_t family) { return device.families[family].timestampValidBits > 0; };
    int graphics = -1, compute = -1, transfer = -1;
    for (uint32_t f = 0; f < device.families.size(); ++f) {
        const uint8_t caps = familyCaps(device.families[f]);
        if (graphics < 0 && (caps & kQueueGraphics) && (caps & kQueueCompute)) graphics = static_cast<int>(f);
        if (compute < 0 && (caps & kQueueCompute) && !(caps & kQueueGraphics)) compute = static_cast<int>(f);
        if (transfer < 0 && caps == kQueueTransfer) transfer = static_cast<int>(f);
    }
    if (graphics < 0) {
        throw CompileError("device '" + device.name + "' has no queue family with graphics and compute");
    }
    const auto g = static_cast<uint32_t>(graphics);
    std::array<LaneQueue, kLaneCount> lanes{};
    lanes[static_cast<size_t>(Lane::Graphics)] = {g, 0, timestamps(g)};
    if (compute >= 0) {
        const auto c = static_cast<uint32_t>(compute);
        lanes[static_cast<size_t>(Lane::AsyncCompute)] = {c, 0, timestamps(c)};
    } else {
        const uint32_t queue = device.families[g].queueCount > 1 ? 1 : 0;
        lanes[static_cast<size_t>(Lane::AsyncCompute)] = {g, queue, timestamps(g)};
    }
    if (transfer >= 0) {
        const auto t = static_cast<uint32_t>(transfer);
        lanes[static_cast<size_t>(Lane::Transfer)] = {t, 0, timestamps(t)};
    } else {
        lanes[static_cast<size_t>(Lane::Transfer)] = {g, 0, timestamps(g)};
    }
    return lanes;
}

// The ordering edges in one flat table: pass p's successors, ascending, at [begin[p], begin[p + 1]).
struct Successors {
    std::vector<uint32_t> begin;
    std::vector<uint32_t> to;
    std::span<const uint32_t> of(uint32_t p) const { return {to.data() + begin[p], begin[p + 1] - begin[p]}; }
};

struct Reach {
    VkDeviceSize lowest;  // over this entry and every one before it in the heap's list
    VkDeviceSize highest;
};

}  // namespace

struct CompileWorkspace::Scratch {
    std::vector<uint32_t> nameTable;
    std::vector<MergedUse> mergedStore;
    std::vector<uint32_t> mergedBegin;
    std::vector<uint32_t> versions;
    std::vector<uint32_t> producerBegin;
    std::vector<uint32_t> producers;
    std::vector<bool> needed;
    std::vector<uint32_t> stack;
    std::vector<std::pair<uint32_t, uint32_t>> edges;
    Successors successors;
    std::vector<uint32_t> indegree;
    std::vector<uint32_t> ready;
    std::vector<std::vector<uint32_t>> families;  // the first resources.size() are in use
    std::vector<PlacementRequest> requests;
    std::vector<uint32_t> placedResource;
    MemoryPlanScratch planScratch;
    MemoryPlan plan;
    std::vector<std::vector<size_t>> byEnd;  // the first heaps.size() are in use
    std::vector<std::vector<Reach>> reach;
    std::vector<size_t> kept;
    std::pmr::unsynchronized_pool_resource pool;
    std::vector<HazardState> states;  // the first resources.size() are in use
};

CompileWorkspace::CompileWorkspace() : scratch_(std::make_unique<Scratch>()) {}
CompileWorkspace::~CompileWorkspace() = default;

namespace {

class Compiler {
public:
    using Scratch = CompileWorkspace::Scratch;
    Compiler(const GraphDecl& graph, const DeviceDesc& device, Scratch& scratch, CompiledGraph& out)
        : graph_(graph), device_(device), out_(out), s_(scratch), mergedStore_(scratch.mergedStore),
          mergedBegin_(scratch.mergedBegin), versions_(scratch.versions), producerBegin_(scratch.producerBegin),
          producers_(scratch.producers), needed_(scratch.needed), states_(scratch.states) {}

    void run() {
        out_.deviceName = device_.name;
        out_.viewCount = graph_.viewCount;
        out_.lanes = assignLanes(device_);
        out_.unaliasedBytes = 0;
        checkDeclarations();
        mergeUses();
        linkVersions();
        cull();
        order();
        formBatches();
        describeResources();
        placeTransients();
        synchronize();
    }

private:
    [[noreturn]] void fail(const std::string& message) const { throw CompileError(message); }

    const PassDecl& pass(uint32_t index) const { return graph_.passes[index]; }
    const ResourceDecl& resource(uint32_t index) const { return graph_.resources[index]; }
    std::string where(uint32_t passIndex, uint32_t resourceIndex) const {
        return "pass '" + pass(passIndex).name + "' (resource '" + resource(resourceIndex).name + "')";
    }

    void checkDeclarations() const {
        if (graph_.viewCount == 0) fail("the graph has a view count of 0");
        if (graph_.viewCount > 1 && graph_.viewCount > device_.maxMultiviewViewCount) {
            fail("the graph has " + std::to_string(graph_.viewCount) + " views but device '" +
                 device_.name + "' supports " + std::to_string(device_.maxMultiviewViewCount));
        }
        if (auto twice = firstRepeatedName(graph_.resources, s_.nameTable)) fail("two resources are named '" + *twice + "'");
        for (const ResourceDecl& decl : graph_.resources) {
            if (decl.kind == ResourceKind::Image) {
                const ImageDesc& image = decl.image;
                if (image.width == 0 || image.height == 0 || image.mipLevels == 0) {
                    fail("image '" + decl.name + "' has a zero extent or mip count");
                }
                if (image.width > device_.maxImageDimension2D ||
                    image.height > device_.maxImageDimension2D) {
                    fail("image '" + decl.name + "' is larger than the device's limit of " +
                         std::to_string(device_.maxImageDimension2D));
                }
            } else if (decl.buffer.size == 0) {
                fail("buffer '" + decl.name + "' has size 0");
            }
            if (decl.output && !decl.import) {
                fail("'" + decl.name + "' is marked as output but is transient: outputs are imported");
            }
        }
        if (auto twice = firstRepeatedName(graph_.passes, s_.nameTable)) fail("two passes are named '" + *twice + "'");
        for (uint32_t p = 0; p < graph_.passes.size(); ++p) {
            for (const ResourceUse& use : pass(p).uses) {
                if (use.resource >= graph_.resources.size()) {
                    fail("pass '" + pass(p).name + "' uses resource #" + std::to_string(use.resource) +
                         ", which is not declared");
                }
                checkUse(p, use);
            }
        }
    }

    void checkUse(uint32_t p, const ResourceUse& use) const {
        const AccessInfo& info = accessInfo(use.access);
        const ResourceDecl& decl = resource(use.resource);
        auto at = [&] { return where(p, use.resource); };
        const bool image = decl.kind == ResourceKind::Image;
        if (image && !info.imageAllowed) fail(at() + ": " + std::string(accessName(use.access)) + " is not an image access");
        if (!image && !info.bufferAllowed) fail(at() + ": " + std::string(accessName(use.access)) + " is not a buffer access");
        if ((info.queueCaps & queueClassCaps(pass(p).queue)) != info.queueCaps) {
            fail(at() + ": a " + std::string(queueClassName(pass(p).queue)) + " pass cannot perform " +
                 std::string(accessName(use.access)));
        }
        if (image) {
            VkFormatFeatureFlags2 need = requiredFormatFeature(use.access);
            auto found = device_.optimalFormatFeatures.find(decl.image.format);
            VkFormatFeatureFlags2 have = found == device_.optimalFormatFeatures.end() ? 0 : found->second;
            if ((have & need) != need) {
                fail(at() + ": device '" + device_.name + "' cannot use format " +
                     std::to_string(decl.image.format) + " for " + std::string(accessName(use.access)));
            }
            if (decl.import && (decl.import->imageUsage & info.imageUsage) != info.imageUsage) {
                fail(at() + ": the imported image was not created with the usage " +
                     std::string(accessName(use.access)) + " needs");
            }
        } else if (decl.import && (decl.import->bufferUsage & info.bufferUsage) != info.bufferUsage) {
            fail(at() + ": the imported buffer was not created with the usage " +
                 std::string(accessName(use.access)) + " needs");
        }
        const bool attachment = use.access == Access::ColorAttachment || use.access == Access::DepthReadStencilWrite ||
                                use.access == Access::DepthStencilAttachment;
        if (use.load != LoadOp::Load && !attachment) {
            fail(at() + ": only colour and depth-stencil attachments may clear or discard");
        }
    }

    void mergeUses() {
        size_t useCount = 0;
        for (const PassDecl& decl : graph_.passes) useCount += decl.uses.size();
        mergedStore_.clear();
        mergedStore_.reserve(useCount);
        mergedBegin_.assign(1, 0);
        for (uint32_t p = 0; p < graph_.passes.size(); ++p) {
            const auto first = static_cast<std::ptrdiff_t>(mergedBegin_.back());
            for (const ResourceUse& use : pass(p).uses) {
                const AccessInfo& info = accessInfo(use.access);
                const bool image = resource(use.resource).kind == ResourceKind::Image;
                auto existing = std::find_if(mergedStore_.begin() + first, mergedStore_.end(),
                                             [&](const MergedUse& m) { return m.resource == use.resource; });
                if (existing == mergedStore_.end()) {
                    MergedUse m;
                    m.resource = use.resource;
                    m.version = use.version;
                    m.stages = info.stages;
                    m.access = info.access;
                    m.layout = image ? info.layout : VK_IMAGE_LAYOUT_UNDEFINED;
                    m.writes = info.writes;
                    // A clear of the stencil alone keeps the depth, so only whole attachments discard.
                    m.discardsPrevious = use.load != LoadOp::Load && use.access != Access::DepthReadStencilWrite;
                    mergedStore_.push_back(m);
                    continue;
                }
                if (existing->version != use.version) {
                    fail(where(p, use.resource) + ": the pass names two versions of the resource");
                }
                if (image && existing->layout != info.layout) {
                    fail(where(p, use.resource) + ": the pass uses the image in two layouts");
                }
                if (existing->writes && info.writes) {
                    fail(where(p, use.resource) + ": the pass writes the resource twice");
                }
                existing->stages |= info.stages;
                existing->access |= info.access;
                existing->writes = existing->writes || info.writes;
                existing->discardsPrevious = false;  // another use of the same pass reads it
            }
            mergedBegin_.push_back(static_cast<uint32_t>(mergedStore_.size()));
        }
    }

    // Producers and readers of each (resource, version).
    void linkVersions() {
        // One flat table: resource r's versions 0..versions_[r] - 1 start at producerBegin_[r].
        versions_.assign(graph_.resources.size(), 0);
        for (const MergedUse& use : mergedStore_) {
            versions_[use.resource] = std::max(versions_[use.resource], use.version + (use.writes ? 2 : 1));
        }
        producerBegin_.resize(graph_.resources.size());
        size_t total = 0;
        for (uint32_t r = 0; r < graph_.resources.size(); ++r) {
            producerBegin_[r] = static_cast<uint32_t>(total);
            total += versions_[r];
        }
        producers_.assign(total, kNoPass);
        for (uint32_t p = 0; p < graph_.passes.size(); ++p) {
            for (const MergedUse& use : merged(p)) {
                if (!use.writes) continue;
                const uint32_t produced = use.version + 1;
                uint32_t& producer = producers_[producerBegin_[use.resource] + produced];
                if (producer != kNoPass) {
                    fail("version " + std::to_string(produced) + " of '" + resource(use.resource).name +
                         "' is written by both pass '" + pass(producer).name + "' and pass '" + pass(p).name + "'");
                }
                producer = p;
            }
        }
        for (uint32_t p = 0; p < graph_.passes.size(); ++p) {
            for (const MergedUse& use : merged(p)) {
                if (use.version == 0) {
                    if (!resource(use.resource).import && !use.writes) {
                        fail(where(p, use.resource) + ": reads the transient before any pass writes it");
                    }
                    continue;
                }
                if (producerOf(use.resource, use.version) == kNoPass) {
                    fail(where(p, use.resource) + ": reads version " + std::to_string(use.version) +
                         ", which no pass writes");
                }
            }
        }
    }

    void cull() {
        needed_.assign(graph_.passes.size(), false);
        std::vector<uint32_t>& stack = s_.stack;
        stack.clear();
        for (uint32_t p = 0; p < graph_.passes.size(); ++p) {
            if (pass(p).sideEffect) stack.push_back(p);
        }
        for (uint32_t r = 0; r < graph_.resources.size(); ++r) {
            if (!resource(r).output) continue;
            // The last version written is the highest one with a producer.
            uint32_t last = versions_[r];
            while (last > 0 && producerOf(r, last - 1) == kNoPass) --last;
            if (last <= 1) fail("output '" + resource(r).name + "' is never written");
            stack.push_back(producerOf(r, last - 1));
        }
        while (!stack.empty()) {
            uint32_t p = stack.back();
            stack.pop_back();
            if (needed_[p]) continue;
            needed_[p] = true;
            for (const MergedUse& use : merged(p)) {
                if (use.version == 0 || use.discardsPrevious) continue;
                stack.push_back(producerOf(use.resource, use.version));
            }
        }
        size_t culled = 0;
        for (uint32_t p = 0; p < graph_.passes.size(); ++p) {
            if (!needed_[p]) refill(out_.culled, culled++) = pass(p).name;
        }
        out_.culled.resize(culled);
    }

    // Data flow (producer before user) and anti-dependence (every user of a version before the
    // pass that overwrites it), then Kahn's algorithm, lowest declaration index first.
    void order() {
        const uint32_t n = static_cast<uint32_t>(graph_.passes.size());
        std::vector<std::pair<uint32_t, uint32_t>>& edges = s_.edges;
        edges.clear();
        auto edge = [&](uint32_t from, uint32_t to) {
            if (from == kNoPass || to == kNoPass || from == to || !needed_[from] || !needed_[to]) return;
            edges.emplace_back(from, to);
        };
        for (uint32_t p = 0; p < n; ++p) {
            for (const MergedUse& use : merged(p)) {
                if (use.version > 0) edge(producerOf(use.resource, use.version), p);
                // Anti-dependence: whoever overwrites the version this pass names comes after it.
                edge(p, producerOf(use.resource, use.version + 1));
            }
        }
        std::sort(edges.begin(), edges.end());
        edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
        Successors& successors = s_.successors;
        successors.begin.assign(n + 1, 0);
        successors.to.clear();
        successors.to.reserve(edges.size());
        std::vector<uint32_t>& indegree = s_.indegree;
        indegree.assign(n, 0);
        for (const auto& [from, to] : edges) {
            ++successors.begin[from + 1];
            successors.to.push_back(to);
            ++indegree[to];
        }
        for (uint32_t p = 0; p < n; ++p) successors.begin[p + 1] += successors.begin[p];
        // A min-heap of the ready passes, kept in the workspace's vector.
        std::vector<uint32_t>& ready = s_.ready;
        ready.clear();
        const auto push = [&](uint32_t p) {
            ready.push_back(p);
            std::push_heap(ready.begin(), ready.end(), std::greater<>());
        };
        for (uint32_t p = 0; p < n; ++p) {
            if (needed_[p] && indegree[p] == 0) push(p);
        }
        size_t placed = 0;
        while (!ready.empty()) {
            std::pop_heap(ready.begin(), ready.end(), std::greater<>());
            const uint32_t p = ready.back();
            ready.pop_back();
            CompiledPass& compiled = refill(out_.passes, placed++);
            compiled.decl = p;
            compiled.name = pass(p).name;
            compiled.lane = laneOf(pass(p));
            compiled.batch = 0;
            compiled.before.images.clear();
            compiled.before.memory = {};
            compiled.after.images.clear();
            compiled.after.memory = {};
            for (uint32_t next : successors.of(p)) {
                if (--indegree[next] == 0) push(next);
            }
        }
        out_.passes.resize(placed);
        const auto neededCount = static_cast<size_t>(std::count(needed_.begin(), needed_.end(), true));
        if (out_.passes.size() != neededCount) reportCycle(successors, indegree);
    }

    [[noreturn]] void reportCycle(const Successors& successors,
                                  const std::vector<uint32_t>& indegree) const {
        // Walk the passes that never became ready: each has a predecessor among them, so the walk
        // must revisit a pass, and the revisited stretch is a cycle.
        uint32_t start = 0;
        while (!(needed_[start] && indegree[start] > 0)) ++start;
        std::vector<uint32_t> path{start};
        std::map<uint32_t, size_t> seen{{start, 0}};
        while (true) {
            uint32_t current = path.back(), next = current;
            for (uint32_t s : successors.of(current)) {
                if (indegree[s] > 0) {
                    next = s;
                    break;
                }
            }
            auto found = seen.find(next);
            if (found != seen.end()) {
                std::string text;
                for (size_t i = found->second; i < path.size(); ++i) text += "'" + pass(path[i]).name + "' -> ";
                fail("the graph has a cycle: " + text + "'" + pass(next).name + "'");
            }
            seen[next] = path.size();
            path.push_back(next);
        }
    }

    void formBatches() {
        std::array<uint32_t, kLaneCount> count{};
        size_t batches = 0;
        for (uint32_t i = 0; i < out_.passes.size(); ++i) {
            CompiledPass& compiled = out_.passes[i];
            if (batches == 0 || out_.batches[batches - 1].lane != compiled.lane) {
                Batch& batch = refill(out_.batches, batches++);
                batch.lane = compiled.lane;
                batch.value = ++count[static_cast<size_t>(compiled.lane)];
                batch.passes.clear();
                batch.waits.clear();
                uint32_t length = 1;  // sized once: a batch's list would otherwise grow pass by pass
                while (i + length < out_.passes.size() && out_.passes[i + length].lane == compiled.lane) ++length;
                batch.passes.reserve(length);
            }
            out_.batches[batches - 1].passes.push_back(i);
            compiled.batch = static_cast<uint32_t>(batches - 1);
        }
        out_.batches.resize(batches);
    }

    void describeResources() {
        out_.resources.resize(graph_.resources.size());
        std::vector<std::vector<uint32_t>>& families = s_.families;  // per resource, sorted
        for (uint32_t r = 0; r < graph_.resources.size(); ++r) {
            CompiledResource& res = out_.resources[r];
            res.decl = r;
            res.name = resource(r).name;
            res.transient = !resource(r).import;
            res.used = false;
            res.firstPass = 0;
            res.lastPass = 0;
            res.layers = resource(r).kind == ResourceKind::Image && resource(r).image.perView ? graph_.viewCount : 1;
            res.imageUsage = 0;
            res.bufferUsage = 0;
            res.sharing = Sharing::Exclusive;
            res.families.clear();
            res.heap = 0;
            res.offset = 0;
            res.size = 0;
            res.aliases.clear();
            refill(families, r).clear();
        }
        for (uint32_t i = 0; i < out_.passes.size(); ++i) {
            const CompiledPass& compiled = out_.passes[i];
            for (const ResourceUse& use : pass(compiled.decl).uses) {
                CompiledResource& res = out_.resources[use.resource];
                if (!res.used) res.firstPass = i;
                res.used = true;
                res.lastPass = i;
                res.imageUsage |= accessInfo(use.access).imageUsage;
                res.bufferUsage |= accessInfo(use.access).bufferUsage;
                std::vector<uint32_t>& used = families[use.resource];
                const uint32_t family = out_.lanes[static_cast<size_t>(compiled.lane)].family;
                auto at = std::lower_bound(used.begin(), used.end(), family);
                if (at == used.end() || *at != family) used.insert(at, family);
            }
        }
        for (uint32_t r = 0; r < graph_.resources.size(); ++r) {
            CompiledResource& res = out_.resources[r];
            if (families[r].size() > 1) {
                res.sharing = Sharing::Concurrent;
                res.families.assign(families[r].begin(), families[r].end());
            }
            if (const auto& import = resource(r).import) {
                res.imageUsage = import->imageUsage;
                res.bufferUsage = import->bufferUsage;
                if (families[r].size() <= 1) continue;
                for (uint32_t family : families[r]) {
                    if (std::find(import->queueFamilies.begin(), import->queueFamilies.end(), family) ==
                        import->queueFamilies.end()) {
                        fail("imported '" + res.name + "' is used on queue family " + std::to_string(family) +
                             " but was not created for concurrent use by it");
                    }
                }
                res.families = import->queueFamilies;
            }
        }
    }

    void placeTransients() {
        std::vector<PlacementRequest>& requests = s_.requests;
        std::vector<uint32_t>& placedResource = s_.placedResource;
        requests.clear();
        placedResource.clear();
        for (CompiledResource& res : out_.resources) {
            if (!res.transient || !res.used) continue;
            if (!device_.memoryRequirements) fail("device '" + device_.name + "' has no memory requirements query");
            TransientQuery query{&resource(res.decl), res.imageUsage, res.bufferUsage, res.layers, &res.families};
            PlacementRequest request{res.firstPass, res.lastPass, device_.memoryRequirements(query)};
            res.size = request.requirements.size;
            out_.unaliasedBytes += res.size;
            requests.push_back(request);
            placedResource.push_back(res.decl);
        }
        MemoryPlan& plan = s_.plan;
        planMemory(requests, s_.planScratch, plan);
        out_.heaps = plan.heaps;
        for (size_t i = 0; i < requests.size(); ++i) {
            CompiledResource& res = out_.resources[placedResource[i]];
            res.heap = plan.placements[i].heap;
            res.offset = plan.placements[i].offset;
        }
        findAliases(requests, placedResource);
    }

    // For each transient, the earlier transients whose memory it reuses, latest first. One that a
    // later occupant's range covers is left out: that occupant already started after it, and the
    // transient starts after that occupant, so the order holds without the older dependency.
    //
    // Each heap's transients are walked backwards from the latest that ends before this one starts,
    // and the walk stops as soon as nothing older can add an alias: when none of the older ones
    // reaches this one's memory, or one already kept covers all of it they reach. Memory overlap
    // implies disjoint lifetimes (the plan's invariant), so every older one it skips is covered.
    void findAliases(const std::vector<PlacementRequest>& requests, const std::vector<uint32_t>& placedResource) {
        auto placed = [&](size_t i) -> const CompiledResource& { return out_.resources[placedResource[i]]; };
        std::vector<std::vector<size_t>>& byEnd = s_.byEnd;  // per heap: by last pass, then index descending
        std::vector<std::vector<Reach>>& reach = s_.reach;
        for (size_t h = 0; h < out_.heaps.size(); ++h) {
            refill(byEnd, h).clear();
            refill(reach, h).clear();
        }
        for (size_t i = 0; i < requests.size(); ++i) byEnd[placed(i).heap].push_back(i);
        for (size_t h = 0; h < out_.heaps.size(); ++h) {
            std::sort(byEnd[h].begin(), byEnd[h].end(), [&](size_t a, size_t b) {
                return requests[a].lastPass != requests[b].lastPass ? requests[a].lastPass < requests[b].lastPass : a > b;
            });
            Reach sofar{~VkDeviceSize{0}, 0};
            for (size_t i : byEnd[h]) {
                sofar = {std::min(sofar.lowest, placed(i).offset), std::max(sofar.highest, placed(i).offset + placed(i).size)};
                reach[h].push_back(sofar);
            }
        }
        std::vector<size_t>& kept = s_.kept;
        for (size_t i = 0; i < requests.size(); ++i) {
            CompiledResource& res = out_.resources[placedResource[i]];
            const std::vector<size_t>& list = byEnd[res.heap];
            auto covers = [&](size_t k, VkDeviceSize begin, VkDeviceSize end) {
                return placed(k).offset <= begin && end <= placed(k).offset + placed(k).size;
            };
            const auto endsBefore = std::partition_point(list.begin(), list.end(), [&](size_t j) {
                return requests[j].lastPass < requests[i].firstPass;
            });
            kept.clear();
            for (size_t at = static_cast<size_t>(endsBefore - list.begin()); at-- > 0;) {
                const VkDeviceSize lowest = std::max(reach[res.heap][at].lowest, res.offset);
                const VkDeviceSize highest = std::min(reach[res.heap][at].highest, res.offset + res.size);
                if (lowest >= highest) break;
                if (std::any_of(kept.begin(), kept.end(), [&](size_t k) { return covers(k, lowest, highest); })) break;
                const size_t j = list[at];
                const CompiledResource& older = placed(j);
                const VkDeviceSize begin = std::max(older.offset, res.offset);
                const VkDeviceSize end = std::min(older.offset + older.size, res.offset + res.size);
                if (begin >= end) continue;
                const bool covered = std::any_of(kept.begin(), kept.end(), [&](size_t k) {
                    return requests[j].lastPass < requests[k].firstPass && covers(k, begin, end);
                });
                if (!covered) kept.push_back(j);
            }
            for (size_t j : kept) res.aliases.push_back(placedResource[j]);
            std::sort(res.aliases.begin(), res.aliases.end());
        }
    }

    // The hazard walk: each use is checked against the resource's last writes and the reads since;
    // a dependency on the same lane becomes a barrier, one across lanes a semaphore wait (which
    // orders all memory) plus, where the layout changes, a barrier chained from the wait's stages.
    void synchronize() {
        for (size_t r = 0; r < graph_.resources.size(); ++r) refill(states_, r, &s_.pool).reset();
        for (uint32_t i = 0; i < out_.passes.size(); ++i) {
            CompiledPass& compiled = out_.passes[i];
            for (const MergedUse& use : merged(compiled.decl)) {
                const CompiledResource& res = out_.resources[use.resource];
                if (res.firstPass == i) initialState(use.resource);
                applyUse(compiled, use, compiled.before);
            }
        }
        for (uint32_t r = 0; r < graph_.resources.size(); ++r) {
            const CompiledResource& res = out_.resources[r];
            const auto& import = resource(r).import;
            if (!res.used || !import || !import->final) continue;
            CompiledPass& last = out_.passes[res.lastPass];
            MergedUse exportUse;
            exportUse.resource = r;
            exportUse.stages = import->final->stages;
            exportUse.access = import->final->access;
            exportUse.layout = resource(r).kind == ResourceKind::Image ? import->final->layout
                                                                       : VK_IMAGE_LAYOUT_UNDEFINED;
            exportUse.writes = true;  // the external user may do anything: order after everything
            applyUse(last, exportUse, last.after);
        }
        for (Batch& batch : out_.batches) {
            std::sort(batch.waits.begin(), batch.waits.end(),
                      [](const SemaphoreWait& a, const SemaphoreWait& b) { return a.lane < b.lane; });
        }
    }

    void initialState(uint32_t r) {
        HazardState& state = states_[r];
        if (const auto& import = resource(r).import) {
            state.layout = import->initial.layout;
            if (import->initial.stages != 0) {
                state.writes.push_back({true, Lane::Graphics, 0, import->initial.stages, import->initial.access});
            }
            return;
        }
        // A transient starts undefined, after every access of the transients whose memory it reuses.
        for (uint32_t alias : out_.resources[r].aliases) {
            const HazardState& previous = states_[alias];
            state.writes.insert(state.writes.end(), previous.writes.begin(), previous.writes.end());
            state.reads.insert(state.reads.end(), previous.reads.begin(), previous.reads.end());
        }
        state.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    }

    void applyUse(CompiledPass& compiled, const MergedUse& use, Barriers& target) {
        HazardState& state = states_[use.resource];
        const bool image = resource(use.resource).kind == ResourceKind::Image;
        const bool layoutChange = image && state.layout != use.layout;
        const bool writes = use.writes || layoutChange;
        const Lane lane = compiled.lane;
        Batch& batch = out_.batches[compiled.batch];
        const Visible& visible = state.visible[static_cast<size_t>(lane)];
        const bool alreadyVisible = (visible.stages & use.stages) == use.stages &&
                                    (visible.access & use.access) == use.access &&
                                    (visible.onlyInBatch == 0 || visible.onlyInBatch == compiled.batch + 1);

        MemoryBarrier dep;  // accumulated barrier for this use on this lane
        auto depend = [&](const AccessRecord& prior, bool memory) {
            if (prior.external || prior.lane == lane) {
                dep.srcStages |= prior.stages;
                if (memory) dep.srcAccess |= prior.access & kWriteAccessBits;
                dep.dstStages |= use.stages;
                if (memory) dep.dstAccess |= use.access;
                return;
            }
            addWait(batch, prior.lane, prior.batchValue, use.stages);
            if (layoutChange) {
                dep.srcStages |= use.stages;
                dep.dstStages |= use.stages;
                dep.dstAccess |= use.access;
            }
        };
        if (writes || !alreadyVisible) {
            for (const AccessRecord& w : state.writes) depend(w, true);
        }
        if (writes) {
            for (const AccessRecord& r : state.reads) depend(r, false);
        }
        if (layoutChange && dep.dstStages == 0) {
            dep.dstStages = use.stages;
            dep.dstAccess = use.access;
        }
        if (layoutChange && dep.dstAccess == 0) dep.dstAccess = use.access;

        if (image && (dep.srcStages != 0 || dep.dstStages != 0 || layoutChange)) {
            ImageBarrier barrier{use.resource, dep.srcStages, dep.srcAccess, dep.dstStages, dep.dstAccess,
                                 state.layout, use.layout};
            mergeImageBarrier(target, barrier);
        } else if (!image && !dep.empty()) {
            target.memory.srcStages |= dep.srcStages;
            target.memory.srcAccess |= dep.srcAccess;
            target.memory.dstStages |= dep.dstStages;
            target.memory.dstAccess |= dep.dstAccess;
        }

        const uint32_t batchValue = batch.value;
        AccessRecord record{false, lane, batchValue, use.stages, use.access};
        const bool crossLaneWait = std::any_of(state.writes.begin(), state.writes.end(), [&](const AccessRecord& w) {
            return !w.external && w.lane != lane;
        });
        if (writes) {
            state.writes = {record};
            if (!use.writes) state.writes.front().access = VK_ACCESS_2_NONE;  // the transition itself
            state.reads.clear();
            state.visible = {};
            if (!use.writes) {
                state.reads.push_back(record);
                state.visible[static_cast<size_t>(lane)] = {use.stages, use.access, 0};
            }
        } else {
            state.reads.push_back(record);
            Visible& mine = state.visible[static_cast<size_t>(lane)];
            if (!alreadyVisible) {
                uint32_t scope = crossLaneWait ? compiled.batch + 1 : 0;
                if (mine.onlyInBatch != scope) mine = {};
                mine.stages |= use.stages;
                mine.access |= use.access;
                mine.onlyInBatch = scope;
            }
        }
        state.layout = image ? use.layout : state.layout;
    }

    static void mergeImageBarrier(Barriers& target, const ImageBarrier& barrier) {
        for (ImageBarrier& existing : target.images) {
            if (existing.resource == barrier.resource) {
                existing.srcStages |= barrier.srcStages;
                existing.srcAccess |= barrier.srcAccess;
                existing.dstStages |= barrier.dstStages;
                existing.dstAccess |= barrier.dstAccess;
                existing.newLayout = barrier.newLayout;
                return;
            }
        }
        target.images.push_back(barrier);
    }

    static void addWait(Batch& batch, Lane lane, uint32_t value, VkPipelineStageFlags2 stages) {
        for (SemaphoreWait& wait : batch.waits) {
            if (wait.lane == lane) {
                wait.value = std::max(wait.value, value);
                wait.stages |= stages;
                return;
            }
        }
        batch.waits.push_back({lane, value, stages});
    }

    const GraphDecl& graph_;
    const DeviceDesc& device_;
    CompiledGraph& out_;
    Scratch& s_;
    // Each pass's merged uses, pass p's at [mergedBegin_[p], mergedBegin_[p + 1]).
    std::vector<MergedUse>& mergedStore_;
    std::vector<uint32_t>& mergedBegin_;
    std::span<const MergedUse> merged(uint32_t p) const {
        return {mergedStore_.data() + mergedBegin_[p], mergedBegin_[p + 1] - mergedBegin_[p]};
    }
    static constexpr uint32_t kNoPass = ~0u;
    uint32_t producerOf(uint32_t r, uint32_t version) const {
        return version < versions_[r] ? producers_[producerBegin_[r] + version] : kNoPass;
    }
    std::vector<uint32_t>& versions_;       // per resource: how many versions are named or written
    std::vector<uint32_t>& producerBegin_;  // per resource: where its versions start in producers_
    std::vector<uint32_t>& producers_;      // the pass writing each version, or kNoPass
    std::vector<bool>& needed_;
    std::vector<HazardState>& states_;
};

}  // namespace

void compile(const GraphDecl& graph, const DeviceDesc& device, CompileWorkspace& workspace, CompiledGraph& out) {
    Compiler(graph, device, *workspace.scratch_, out).run();
}

CompiledGraph compile(const GraphDecl& graph, const DeviceDesc& device) {
    CompileWorkspace workspace;
    CompiledGraph out;
    compile(graph, device, workspace, out);
    return out;
}

}  // namespace phantom::graph
