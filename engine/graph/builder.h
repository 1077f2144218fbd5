// A small declaration front end over GraphDecl: passes are declared in a setup callback, and a
// write hands back the next version of the resource, so a later read cannot name a stale one.
#pragma once

#include "engine/graph/desc.h"
#include "engine/graph/handles.h"

#include <string>
#include <type_traits>

namespace phantom::graph {

class PassBuilder {
public:
    PassBuilder(GraphDecl& graph, size_t pass) : graph_(graph), pass_(pass) {}

    ImageRef createImage(std::string name, const ImageDesc& desc);
    BufferRef createBuffer(std::string name, VkDeviceSize size);
    void read(ImageRef ref, Access access) { addRead(ref.id, ref.version, access); }
    void read(BufferRef ref, Access access) { addRead(ref.id, ref.version, access); }
    [[nodiscard]] ImageRef write(ImageRef ref, Access access, LoadOp load = LoadOp::Load, ClearValue clear = {}) {
        return {ref.id, addWrite(ref.id, ref.version, access, load, clear)};
    }
    [[nodiscard]] BufferRef write(BufferRef ref, Access access, LoadOp load = LoadOp::Load, ClearValue clear = {}) {
        return {ref.id, addWrite(ref.id, ref.version, access, load, clear)};
    }
    void sideEffect() { graph_.passes[pass_].sideEffect = true; }

private:
    void addRead(uint32_t resource, uint32_t version, Access access);
    uint32_t addWrite(uint32_t resource, uint32_t version, Access access, LoadOp load, ClearValue clear);  // the new version
    PassDecl& pass() { return graph_.passes[pass_]; }
    GraphDecl& graph_;
    size_t pass_;  // an index: creating resources must not invalidate it
};

class GraphBuilder {
public:
    explicit GraphBuilder(uint32_t viewCount = 1) { graph_.viewCount = viewCount; }

    ImageRef createImage(std::string name, const ImageDesc& desc);
    BufferRef createBuffer(std::string name, VkDeviceSize size);
    ImageRef importImage(std::string name, const ImageDesc& desc, const ImportDesc& import);
    BufferRef importBuffer(std::string name, VkDeviceSize size, const ImportDesc& import);
    void markOutput(ImageRef ref) { graph_.resources.at(ref.id).output = true; }
    void markOutput(BufferRef ref) { graph_.resources.at(ref.id).output = true; }

    // `setup` declares the pass's resources and uses through the PassBuilder and returns its record
    // function (or nothing, for a pass that records no commands of its own).
    template <typename Setup>
    void addPass(std::string name, QueueClass queue, bool async, Setup&& setup) {
        graph_.passes.emplace_back();
        const size_t index = graph_.passes.size() - 1;
        graph_.passes[index].name = std::move(name);
        graph_.passes[index].queue = queue;
        graph_.passes[index].async = async;
        PassBuilder builder(graph_, index);
        if constexpr (std::is_void_v<decltype(setup(builder))>) {
            setup(builder);
        } else {
            std::function<void(PassContext&)> record = setup(builder);
            graph_.passes[index].record = std::move(record);
        }
    }

    uint32_t viewCount() const { return graph_.viewCount; }
    const GraphDecl& decl() const { return graph_; }
    GraphDecl take() { return std::move(graph_); }

private:
    GraphDecl graph_;
};

}  // namespace phantom::graph
