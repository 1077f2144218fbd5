#include "engine/graph/builder.h"

#include <stdexcept>

namespace phantom::graph {
namespace {

uint32_t addResource(GraphDecl& graph, ResourceDecl decl) {
    graph.resources.push_back(std::move(decl));
    return static_cast<uint32_t>(graph.resources.size() - 1);
}

ImageRef transientImage(GraphDecl& graph, std::string name, const ImageDesc& desc) {
    ResourceDecl decl;
    decl.name = std::move(name);
    decl.kind = ResourceKind::Image;
    decl.image = desc;
    return {addResource(graph, std::move(decl))};
}

BufferRef transientBuffer(GraphDecl& graph, std::string name, VkDeviceSize size) {
    ResourceDecl decl;
    decl.name = std::move(name);
    decl.kind = ResourceKind::Buffer;
    decl.buffer.size = size;
    return {addResource(graph, std::move(decl))};
}

}  // namespace

ImageRef PassBuilder::createImage(std::string name, const ImageDesc& desc) {
    return transientImage(graph_, std::move(name), desc);
}

BufferRef PassBuilder::createBuffer(std::string name, VkDeviceSize size) {
    return transientBuffer(graph_, std::move(name), size);
}

ImageRef GraphBuilder::createImage(std::string name, const ImageDesc& desc) {
    return transientImage(graph_, std::move(name), desc);
}

BufferRef GraphBuilder::createBuffer(std::string name, VkDeviceSize size) {
    return transientBuffer(graph_, std::move(name), size);
}

void PassBuilder::addRead(uint32_t resource, uint32_t version, Access access) {
    if (accessInfo(access).writes) {
        throw std::invalid_argument("pass '" + pass().name + "' reads '" +
                                    graph_.resources.at(resource).name + "' with the writing access " +
                                    std::string(accessName(access)) + ": use write()");
    }
    pass().uses.push_back({resource, version, access, LoadOp::Load, {}});
}

uint32_t PassBuilder::addWrite(uint32_t resource, uint32_t version, Access access, LoadOp load, ClearValue clear) {
    if (!accessInfo(access).writes) {
        throw std::invalid_argument("pass '" + pass().name + "' writes '" +
                                    graph_.resources.at(resource).name + "' with the read-only access " +
                                    std::string(accessName(access)) + ": use read()");
    }
    pass().uses.push_back({resource, version, access, load, clear});
    return version + 1;
}

ImageRef GraphBuilder::importImage(std::string name, const ImageDesc& desc,
                                      const ImportDesc& import) {
    ResourceDecl decl;
    decl.name = std::move(name);
    decl.kind = ResourceKind::Image;
    decl.image = desc;
    decl.import = import;
    return {addResource(graph_, std::move(decl))};
}

BufferRef GraphBuilder::importBuffer(std::string name, VkDeviceSize size,
                                       const ImportDesc& import) {
    ResourceDecl decl;
    decl.name = std::move(name);
    decl.kind = ResourceKind::Buffer;
    decl.buffer.size = size;
    decl.import = import;
    return {addResource(graph_, std::move(decl))};
}

}  // namespace phantom::graph
