#include "engine/graph/compile.h"

#include "engine/graph/memory_plan.h"

#include <algorithm>
#include <map>
#include <queue>
#include <set>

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

struct HazardState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    std::vector<AccessRecord> writes;
    std::vector<AccessRecord> reads;
    std::array<Visible, kLaneCount> visible{};
};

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

class Compiler {
public:
    Compiler(const GraphDecl& graph, const DeviceDesc& device) : graph_(graph), device_(device) {}

    CompiledGraph run() {
        out_.deviceName = device_.name;
        out_.viewCount = graph_.viewCount;
        out_.lanes = assignLanes(device_);
        checkDeclarations();
        mergeUses();
        linkVersions();
        cull();
        order();
        formBatches();
        describeResources();
        placeTransients();
        synchronize();
        return std::move(out_);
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
        std::set<std::string> names;
        for (const ResourceDecl& decl : graph_.resources) {
            if (!names.insert(decl.name).second) fail("two resources are named '" + decl.name + "'");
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
        std::set<std::string> passNames;
        for (uint32_t p = 0; p < graph_.passes.size(); ++p) {
            if (!passNames.insert(pass(p).name).second) fail("two passes are named '" + pass(p).name + "'");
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
        const std::string at = where(p, use.resource);
        const bool image = decl.kind == ResourceKind::Image;
        if (image && !info.imageAllowed) fail(at + ": " + std::string(accessName(use.access)) + " is not an image access");
        if (!image && !info.bufferAllowed) fail(at + ": " + std::string(accessName(use.access)) + " is not a buffer access");
        if ((info.queueCaps & queueClassCaps(pass(p).queue)) != info.queueCaps) {
            fail(at + ": a " + std::string(queueClassName(pass(p).queue)) + " pass cannot perform " +
                 std::string(accessName(use.access)));
        }
        if (image) {
            VkFormatFeatureFlags2 need = requiredFormatFeature(use.access);
            auto found = device_.optimalFormatFeatures.find(decl.image.format);
            VkFormatFeatureFlags2 have = found == device_.optimalFormatFeatures.end() ? 0 : found->second;
            if ((have & need) != need) {
                fail(at + ": device '" + device_.name + "' cannot use format " +
                     std::to_string(decl.image.format) + " for " + std::string(accessName(use.access)));
            }
            if (decl.import && (decl.import->imageUsage & info.imageUsage) != info.imageUsage) {
                fail(at + ": the imported image was not created with the usage " +
                     std::string(accessName(use.access)) + " needs");
            }
        } else if (decl.import && (decl.import->bufferUsage & info.bufferUsage) != info.bufferUsage) {
            fail(at + ": the imported buffer was not created with the usage " +
                 std::string(accessName(use.access)) + " needs");
        }
        const bool attachment = use.access == Access::ColorAttachment || use.access == Access::DepthReadStencilWrite ||
                                use.access == Access::DepthStencilAttachment;
        if (use.load != LoadOp::Load && !attachment) {
            fail(at + ": only colour and depth-stencil attachments may clear or discard");
        }
    }

    void mergeUses() {
        merged_.resize(graph_.passes.size());
        for (uint32_t p = 0; p < graph_.passes.size(); ++p) {
            for (const ResourceUse& use : pass(p).uses) {
                const AccessInfo& info = accessInfo(use.access);
                const bool image = resource(use.resource).kind == ResourceKind::Image;
                auto existing = std::find_if(merged_[p].begin(), merged_[p].end(),
                                             [&](const MergedUse& m) { return m.resource == use.resource; });
                if (existing == merged_[p].end()) {
                    MergedUse m;
                    m.resource = use.resource;
                    m.version = use.version;
                    m.stages = info.stages;
                    m.access = info.access;
                    m.layout = image ? info.layout : VK_IMAGE_LAYOUT_UNDEFINED;
                    m.writes = info.writes;
                    // A clear of the stencil alone keeps the depth, so only whole attachments discard.
                    m.discardsPrevious = use.load != LoadOp::Load && use.access != Access::DepthReadStencilWrite;
                    merged_[p].push_back(m);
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
        }
    }

    // Producers and readers of each (resource, version).
    void linkVersions() {
        for (uint32_t p = 0; p < graph_.passes.size(); ++p) {
            for (const MergedUse& use : merged_[p]) {
                auto key = std::make_pair(use.resource, use.version);
                users_[key].push_back(p);
                if (!use.writes) continue;
                auto produced = std::make_pair(use.resource, use.version + 1);
                auto [it, inserted] = producer_.emplace(produced, p);
                if (!inserted) {
                    fail("version " + std::to_string(use.version + 1) + " of '" + resource(use.resource).name +
                         "' is written by both pass '" + pass(it->second).name + "' and pass '" +
                         pass(p).name + "'");
                }
            }
        }
        for (uint32_t p = 0; p < graph_.passes.size(); ++p) {
            for (const MergedUse& use : merged_[p]) {
                if (use.version == 0) {
                    if (!resource(use.resource).import && !use.writes) {
                        fail(where(p, use.resource) + ": reads the transient before any pass writes it");
                    }
                    continue;
                }
                if (!producer_.count({use.resource, use.version})) {
                    fail(where(p, use.resource) + ": reads version " + std::to_string(use.version) +
                         ", which no pass writes");
                }
            }
        }
    }

    void cull() {
        needed_.assign(graph_.passes.size(), false);
        std::vector<uint32_t> stack;
        for (uint32_t p = 0; p < graph_.passes.size(); ++p) {
            if (pass(p).sideEffect) stack.push_back(p);
        }
        for (uint32_t r = 0; r < graph_.resources.size(); ++r) {
            if (!resource(r).output) continue;
            uint32_t last = 0;
            for (const auto& [key, producer] : producer_) {
                if (key.first == r) last = std::max(last, key.second);
            }
            if (last == 0) fail("output '" + resource(r).name + "' is never written");
            stack.push_back(producer_.at({r, last}));
        }
        while (!stack.empty()) {
            uint32_t p = stack.back();
            stack.pop_back();
            if (needed_[p]) continue;
            needed_[p] = true;
            for (const MergedUse& use : merged_[p]) {
                if (use.version == 0 || use.discardsPrevious) continue;
                stack.push_back(producer_.at({use.resource, use.version}));
            }
        }
        for (uint32_t p = 0; p < graph_.passes.size(); ++p) {
            if (!needed_[p]) out_.culled.push_back(pass(p).name);
        }
    }

    // Data flow (producer before user) and anti-dependence (every user of a version before the
    // pass that overwrites it), then Kahn's algorithm, lowest declaration index first.
    void order() {
        const uint32_t n = static_cast<uint32_t>(graph_.passes.size());
        std::vector<std::set<uint32_t>> successors(n);
        std::vector<uint32_t> indegree(n, 0);
        auto edge = [&](uint32_t from, uint32_t to) {
            if (from == to || !needed_[from] || !needed_[to]) return;
            if (successors[from].insert(to).second) ++indegree[to];
        };
        for (uint32_t p = 0; p < n; ++p) {
            for (const MergedUse& use : merged_[p]) {
                auto produced = producer_.find({use.resource, use.version});
                if (use.version > 0 && produced != producer_.end()) edge(produced->second, p);
                if (!use.writes) continue;
                for (uint32_t user : users_[{use.resource, use.version}]) edge(user, p);
            }
        }
        std::priority_queue<uint32_t, std::vector<uint32_t>, std::greater<>> ready;
        for (uint32_t p = 0; p < n; ++p) {
            if (needed_[p] && indegree[p] == 0) ready.push(p);
        }
        while (!ready.empty()) {
            uint32_t p = ready.top();
            ready.pop();
            CompiledPass& compiled = out_.passes.emplace_back();
            compiled.decl = p;
            compiled.name = pass(p).name;
            compiled.lane = laneOf(pass(p));
            for (uint32_t next : successors[p]) {
                if (--indegree[next] == 0) ready.push(next);
            }
        }
        const auto neededCount = static_cast<size_t>(std::count(needed_.begin(), needed_.end(), true));
        if (out_.passes.size() != neededCount) reportCycle(successors, indegree);
    }

    [[noreturn]] void reportCycle(const std::vector<std::set<uint32_t>>& successors,
                                  const std::vector<uint32_t>& indegree) const {
        // Walk the passes that never became ready: each has a predecessor among them, so the walk
        // must revisit a pass, and the revisited stretch is a cycle.
        uint32_t start = 0;
        while (!(needed_[start] && indegree[start] > 0)) ++start;
        std::vector<uint32_t> path{start};
        std::map<uint32_t, size_t> seen{{start, 0}};
        while (true) {
            uint32_t current = path.back(), next = current;
            for (uint32_t s : successors[current]) {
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
        for (uint32_t i = 0; i < out_.passes.size(); ++i) {
            CompiledPass& compiled = out_.passes[i];
            if (out_.batches.empty() || out_.batches.back().lane != compiled.lane) {
                Batch& batch = out_.batches.emplace_back();
                batch.lane = compiled.lane;
                batch.value = ++count[static_cast<size_t>(compiled.lane)];
            }
            out_.batches.back().passes.push_back(i);
            compiled.batch = static_cast<uint32_t>(out_.batches.size() - 1);
        }
    }

    void describeResources() {
        out_.resources.resize(graph_.resources.size());
        for (uint32_t r = 0; r < graph_.resources.size(); ++r) {
            CompiledResource& res = out_.resources[r];
            res.decl = r;
            res.name = resource(r).name;
            res.transient = !resource(r).import;
            res.layers = resource(r).kind == ResourceKind::Image && resource(r).image.perView ? graph_.viewCount : 1;
        }
        std::vector<std::set<uint32_t>> families(graph_.resources.size());
        for (uint32_t i = 0; i < out_.passes.size(); ++i) {
            const CompiledPass& compiled = out_.passes[i];
            for (const ResourceUse& use : pass(compiled.decl).uses) {
                CompiledResource& res = out_.resources[use.resource];
                if (!res.used) res.firstPass = i;
                res.used = true;
                res.lastPass = i;
                res.imageUsage |= accessInfo(use.access).imageUsage;
                res.bufferUsage |= accessInfo(use.access).bufferUsage;
                families[use.resource].insert(out_.lanes[static_cast<size_t>(compiled.lane)].family);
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
        std::vector<PlacementRequest> requests;
        std::vector<uint32_t> placedResource;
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
        MemoryPlan plan = planMemory(requests);
        out_.heaps = plan.heaps;
        for (size_t i = 0; i < requests.size(); ++i) {
            CompiledResource& res = out_.resources[placedResource[i]];
            res.heap = plan.placements[i].heap;
            res.offset = plan.placements[i].offset;
        }
        for (size_t i = 0; i < requests.size(); ++i) findAliases(requests, placedResource, i);
    }

    // The earlier transients whose memory transient i reuses, latest first. One that a later
    // occupant's range covers is left out: that occupant already started after it, and transient i
    // starts after that occupant, so the order holds without the older dependency.
    void findAliases(const std::vector<PlacementRequest>& requests, const std::vector<uint32_t>& placedResource,
                     size_t i) {
        CompiledResource& res = out_.resources[placedResource[i]];
        std::vector<size_t> candidates;
        for (size_t j = 0; j < requests.size(); ++j) {
            const CompiledResource& other = out_.resources[placedResource[j]];
            const bool earlier = requests[j].lastPass < requests[i].firstPass;
            const bool sameMemory = other.heap == res.heap && other.offset < res.offset + res.size &&
                                    res.offset < other.offset + other.size;
            if (earlier && sameMemory) candidates.push_back(j);
        }
        std::sort(candidates.begin(), candidates.end(), [&](size_t a, size_t b) {
            return requests[a].lastPass != requests[b].lastPass ? requests[a].lastPass > requests[b].lastPass : a < b;
        });
        std::vector<size_t> kept;
        for (size_t j : candidates) {
            const CompiledResource& older = out_.resources[placedResource[j]];
            const VkDeviceSize begin = std::max(older.offset, res.offset);
            const VkDeviceSize end = std::min(older.offset + older.size, res.offset + res.size);
            const bool covered = std::any_of(kept.begin(), kept.end(), [&](size_t k) {
                const CompiledResource& later = out_.resources[placedResource[k]];
                return requests[j].lastPass < requests[k].firstPass && later.offset <= begin &&
                       end <= later.offset + later.size;
            });
            if (!covered) kept.push_back(j);
        }
        for (size_t j : kept) res.aliases.push_back(placedResource[j]);
        std::sort(res.aliases.begin(), res.aliases.end());
    }

    // The hazard walk: each use is checked against the resource's last writes and the reads since;
    // a dependency on the same lane becomes a barrier, one across lanes a semaphore wait (which
    // orders all memory) plus, where the layout changes, a barrier chained from the wait's stages.
    void synchronize() {
        states_.resize(graph_.resources.size());
        for (uint32_t i = 0; i < out_.passes.size(); ++i) {
            CompiledPass& compiled = out_.passes[i];
            for (const MergedUse& use : merged_[compiled.decl]) {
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
    CompiledGraph out_;
    std::vector<std::vector<MergedUse>> merged_;
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> producer_;
    std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> users_;
    std::vector<bool> needed_;
    std::vector<HazardState> states_;
};

}  // namespace

CompiledGraph compile(const GraphDecl& graph, const DeviceDesc& device) {
    return Compiler(graph, device).run();
}

}  // namespace phantom::graph
