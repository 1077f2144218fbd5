// A small declaration front end over GraphDecl: passes are declared in a setup callback, and a
// write hands back the next version of the resource, so a later read cannot name a stale one.
#pragma once

#include "engine/graph/desc.h"

#include <string>

namespace phantom::graph {

struct ResourceRef {
    uint32_t id = ~0u;
    uint32_t version = 0;
};

class PassBuilder {
public:
    PassBuilder(GraphDecl& graph, PassDecl& pass) : graph_(graph), pass_(pass) {}

    ResourceRef createImage(std::string name, const ImageDesc& desc);
    ResourceRef createBuffer(std::string name, VkDeviceSize size);
    void read(ResourceRef ref, Access access);
    [[nodiscard]] ResourceRef write(ResourceRef ref, Access access, LoadOp load = LoadOp::Load,
                                    ClearValue clear = {});
    void sideEffect() { pass_.sideEffect = true; }

private:
    GraphDecl& graph_;
    PassDecl& pass_;
};

class GraphBuilder {
public:
    explicit GraphBuilder(uint32_t viewCount = 1) { graph_.viewCount = viewCount; }

    ResourceRef importImage(std::string name, const ImageDesc& desc, const ImportDesc& import);
    ResourceRef importBuffer(std::string name, VkDeviceSize size, const ImportDesc& import);
    void markOutput(ResourceRef ref) { graph_.resources.at(ref.id).output = true; }

    template <typename Setup>
    void addPass(std::string name, QueueClass queue, bool async, Setup&& setup,
                 std::function<void(PassContext&)> record) {
        PassDecl& pass = graph_.passes.emplace_back();
        pass.name = std::move(name);
        pass.queue = queue;
        pass.async = async;
        pass.record = std::move(record);
        PassBuilder builder(graph_, pass);
        setup(builder);
    }

    uint32_t viewCount() const { return graph_.viewCount; }
    const GraphDecl& decl() const { return graph_; }
    GraphDecl take() { return std::move(graph_); }

private:
    GraphDecl graph_;
};

}  // namespace phantom::graph
