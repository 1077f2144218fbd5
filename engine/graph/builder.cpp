#include "engine/graph/builder.h"

#include <stdexcept>

namespace phantom::graph {
namespace {

ResourceRef addResource(GraphDecl& graph, ResourceDecl decl) {
    graph.resources.push_back(std::move(decl));
    return {static_cast<uint32_t>(graph.resources.size() - 1), 0};
}

ResourceRef transientImage(GraphDecl& graph, std::string name, const ImageDesc& desc) {
    ResourceDecl decl;
    decl.name = std::move(name);
    decl.kind = ResourceKind::Image;
    decl.image = desc;
    return addResource(graph, std::move(decl));
}

ResourceRef transientBuffer(GraphDecl& graph, std::string name, VkDeviceSize size) {
    ResourceDecl decl;
    decl.name = std::move(name);
    decl.kind = ResourceKind::Buffer;
    decl.buffer.size = size;
    return addResource(graph, std::move(decl));
}

}  // namespace

ResourceRef PassBuilder::createImage(std::string name, const ImageDesc& desc) {
    return transientImage(graph_, std::move(name), desc);
}

ResourceRef PassBuilder::createBuffer(std::string name, VkDeviceSize size) {
    return transientBuffer(graph_, std::move(name), size);
}

ResourceRef GraphBuilder::createImage(std::string name, const ImageDesc& desc) {
    return transientImage(graph_, std::move(name), desc);
}

ResourceRef GraphBuilder::createBuffer(std::string name, VkDeviceSize size) {
    return transientBuffer(graph_, std::move(name), size);
}

void PassBuilder::read(ResourceRef ref, Access access) {
    if (accessInfo(access).writes) {
        throw std::invalid_argument("pass '" + pass().name + "' reads '" +
                                    graph_.resources.at(ref.id).name + "' with the writing access " +
                                    std::string(accessName(access)) + ": use write()");
    }
    pass().uses.push_back({ref.id, ref.version, access, LoadOp::Load, {}});
}

ResourceRef PassBuilder::write(ResourceRef ref, Access access, LoadOp load, ClearValue clear) {
    if (!accessInfo(access).writes) {
        throw std::invalid_argument("pass '" + pass().name + "' writes '" +
                                    graph_.resources.at(ref.id).name + "' with the read-only access " +
                                    std::string(accessName(access)) + ": use read()");
    }
    pass().uses.push_back({ref.id, ref.version, access, load, clear});
    return {ref.id, ref.version + 1};
}

ResourceRef GraphBuilder::importImage(std::string name, const ImageDesc& desc,
                                      const ImportDesc& import) {
    ResourceDecl decl;
    decl.name = std::move(name);
    decl.kind = ResourceKind::Image;
    decl.image = desc;
    decl.import = import;
    return addResource(graph_, std::move(decl));
}

ResourceRef GraphBuilder::importBuffer(std::string name, VkDeviceSize size,
                                       const ImportDesc& import) {
    ResourceDecl decl;
    decl.name = std::move(name);
    decl.kind = ResourceKind::Buffer;
    decl.buffer.size = size;
    decl.import = import;
    return addResource(graph_, std::move(decl));
}

}  // namespace phantom::graph
