#include "engine/graph/structure.h"

#include <cstring>

namespace phantom::graph {

namespace {

bool sameState(const ExternalState& a, const ExternalState& b) {
    return a.layout == b.layout && a.stages == b.stages && a.access == b.access;
}

bool sameImport(const std::optional<ImportDesc>& a, const std::optional<ImportDesc>& b) {
    if (a.has_value() != b.has_value()) return false;
    if (!a) return true;
    if (a->final.has_value() != b->final.has_value() || (a->final && !sameState(*a->final, *b->final))) return false;
    return sameState(a->initial, b->initial) && a->imageUsage == b->imageUsage && a->bufferUsage == b->bufferUsage &&
           a->queueFamilies == b->queueFamilies;
}

bool sameResource(const ResourceDecl& a, const ResourceDecl& b) {
    return a.name == b.name && a.kind == b.kind && a.image.format == b.image.format && a.image.width == b.image.width &&
           a.image.height == b.image.height && a.image.mipLevels == b.image.mipLevels && a.image.perView == b.image.perView &&
           a.buffer.size == b.buffer.size && sameImport(a.import, b.import) && a.output == b.output;
}

bool sameUse(const ResourceUse& a, const ResourceUse& b) {
    return a.resource == b.resource && a.version == b.version && a.access == b.access && a.load == b.load &&
           std::memcmp(&a.clear, &b.clear, sizeof(ClearValue)) == 0;
}

bool samePass(const PassDecl& a, const PassDecl& b) {
    if (a.name != b.name || a.queue != b.queue || a.async != b.async || a.sideEffect != b.sideEffect ||
        a.uses.size() != b.uses.size()) {
        return false;
    }
    for (size_t i = 0; i < a.uses.size(); ++i) {
        if (!sameUse(a.uses[i], b.uses[i])) return false;
    }
    return true;
}

}  // namespace

bool sameStructure(const GraphDecl& a, const GraphDecl& b) {
    if (a.viewCount != b.viewCount || a.resources.size() != b.resources.size() || a.passes.size() != b.passes.size()) {
        return false;
    }
    for (size_t i = 0; i < a.resources.size(); ++i) {
        if (!sameResource(a.resources[i], b.resources[i])) return false;
    }
    for (size_t i = 0; i < a.passes.size(); ++i) {
        if (!samePass(a.passes[i], b.passes[i])) return false;
    }
    return true;
}

}  // namespace phantom::graph
