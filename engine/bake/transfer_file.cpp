#include "engine/bake/transfer_file.h"

#include "engine/bake/transfer_bake.h"
#include "engine/io/atomic_file.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

namespace phantom::bake {
namespace {

constexpr char kMagic[8] = {'P', 'H', 'N', 'T', 'B', 'A', 'K', 'E'};

uint64_t fnv1a(const std::vector<char>& bytes, size_t length) {
    uint64_t hash = 0xcbf29ce484222325ull;
    for (size_t i = 0; i < length; ++i) hash = (hash ^ static_cast<unsigned char>(bytes[i])) * 0x100000001b3ull;
    return hash;
}

class Writer {
public:
    template <typename T>
    void put(const T& value) {
        const auto* p = reinterpret_cast<const char*>(&value);
        bytes.insert(bytes.end(), p, p + sizeof(T));
    }
    std::vector<char> bytes;
};

class Reader {
public:
    Reader(const std::vector<char>& bytes, const std::string& name) : bytes_(bytes), name_(name) {}
    template <typename T>
    T get() {
        if (offset_ + sizeof(T) > bytes_.size()) throw BakeFileError("bake file '" + name_ + "' is truncated");
        T value;
        std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
        offset_ += sizeof(T);
        return value;
    }
    size_t offset() const { return offset_; }

private:
    const std::vector<char>& bytes_;
    std::string name_;
    size_t offset_ = 0;
};

void putHeader(Writer& w, const BakeHeader& h) {
    for (char c : kMagic) w.put(c);
    w.put(h.version);
    w.put(h.kind);
    w.put(h.transfer);
    w.put(h.order);
    w.put(h.samples);
    w.put(h.sampler);
    w.put(h.bounces);
    w.put(h.albedo);
    w.put(h.seed);
    w.put(h.meshVertices);
    w.put(h.firstVertex);
    w.put(h.vertexCount);
    w.put(h.meshHash);
    w.put(h.occluderHash);
    w.put(h.shardIndex);
    w.put(h.shardCount);
    w.put(h.floatsPerVertex);
}

}  // namespace

void writeBakeFile(const std::filesystem::path& path, const BakeFile& file) {
    if (file.payload.size() != file.header.vertexCount * file.header.floatsPerVertex) {
        throw BakeFileError("bake file '" + path.string() + "': payload does not match its header");
    }
    Writer w;
    putHeader(w, file.header);
    for (float f : file.payload) w.put(f);
    w.put(fnv1a(w.bytes, w.bytes.size()));
    io::writeFileAtomically(path, w.bytes);
}

BakeFile readBakeFile(const std::filesystem::path& path) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) throw BakeFileError("bake file '" + path.string() + "' is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw BakeFileError("cannot open bake file '" + path.string() + "'");
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string name = path.string();
    Reader r(bytes, name);
    char magic[8];
    for (char& c : magic) c = r.get<char>();
    if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) throw BakeFileError("'" + name + "' is not a phantom bake file");
    BakeFile file;
    BakeHeader& h = file.header;
    h.version = r.get<uint32_t>();
    if (h.version < kOldestBakeFileVersion || h.version > kBakeFileVersion) {
        throw BakeFileError("bake file '" + name + "' has version " + std::to_string(h.version) + ", this build reads versions " +
                            std::to_string(kOldestBakeFileVersion) + " to " + std::to_string(kBakeFileVersion));
    }
    h.kind = r.get<uint32_t>();
    h.transfer = r.get<uint32_t>();
    h.order = r.get<uint32_t>();
    h.samples = r.get<uint32_t>();
    h.sampler = r.get<uint32_t>();
    h.bounces = r.get<uint32_t>();
    h.albedo = r.get<float>();
    h.seed = r.get<uint64_t>();
    h.meshVertices = r.get<uint64_t>();
    h.firstVertex = r.get<uint64_t>();
    h.vertexCount = r.get<uint64_t>();
    h.meshHash = r.get<uint64_t>();
    h.occluderHash = r.get<uint64_t>();
    h.shardIndex = r.get<uint32_t>();
    h.shardCount = r.get<uint32_t>();
    h.floatsPerVertex = r.get<uint32_t>();
    // Each count is bounded by the file's length before any product of them, so none overflows.
    const uint64_t maxFloatsPerVertex = 1 + 2 * 16 * 16;  // a receiver at order 16
    const bool countsFit = h.vertexCount <= bytes.size() && h.firstVertex <= h.meshVertices &&
                           h.vertexCount <= h.meshVertices - h.firstVertex && h.floatsPerVertex <= maxFloatsPerVertex;
    const uint64_t floats = countsFit ? h.vertexCount * h.floatsPerVertex : 0;
    if (!countsFit || h.order < 1 || h.order > 16 || floats * sizeof(float) > bytes.size()) {
        throw BakeFileError("bake file '" + name + "' has an inconsistent header (or is truncated)");
    }
    file.payload.resize(floats);
    for (float& f : file.payload) f = r.get<float>();
    const size_t hashed = r.offset();
    const uint64_t stored = r.get<uint64_t>();
    if (r.offset() != bytes.size()) throw BakeFileError("bake file '" + name + "' has trailing bytes");
    if (stored != fnv1a(bytes, hashed)) throw BakeFileError("bake file '" + name + "' is corrupted (checksum mismatch)");
    return file;
}

BakeFile mergeShards(const std::vector<BakeFile>& shards, const std::vector<std::string>& names) {
    if (shards.empty()) throw BakeFileError("merge needs at least one shard");
    std::vector<size_t> order(shards.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return shards[a].header.firstVertex < shards[b].header.firstVertex; });
    BakeFile merged;
    merged.header = shards[order[0]].header;
    merged.header.firstVertex = 0;
    merged.header.vertexCount = 0;
    merged.header.shardIndex = 0;
    merged.header.shardCount = 1;
    for (size_t i : order) {
        if (shards[i].header.version != merged.header.version) {
            throw BakeFileError("shard '" + names[i] + "' has bake file version " + std::to_string(shards[i].header.version) +
                                ", shard '" + names[order[0]] + "' version " + std::to_string(merged.header.version) +
                                ": the versions sum the transfer differently, so their shards do not join into the bytes of "
                                "one bake; bake every shard with the same build");
        }
    }
    // Settings first: a shard of another mesh would otherwise be reported as a gap.
    for (size_t i : order) {
        BakeHeader h = shards[i].header;
        h.firstVertex = merged.header.firstVertex;
        h.vertexCount = merged.header.vertexCount;
        h.shardIndex = 0;
        h.shardCount = 1;
        if (std::memcmp(&h, &merged.header, sizeof(BakeHeader)) != 0) {
            throw BakeFileError("shard '" + names[i] + "' was baked with other settings or for another mesh");
        }
    }
    for (size_t i : order) {
        const BakeHeader& h = shards[i].header;
        if (h.firstVertex != merged.header.vertexCount) {
            throw BakeFileError("shard '" + names[i] + "' starts at vertex " + std::to_string(h.firstVertex) + ", expected " +
                                std::to_string(merged.header.vertexCount) + " (a shard is missing or overlaps)");
        }
        merged.payload.insert(merged.payload.end(), shards[i].payload.begin(), shards[i].payload.end());
        merged.header.vertexCount += shards[i].header.vertexCount;
    }
    if (merged.header.vertexCount != merged.header.meshVertices) {
        throw BakeFileError("the shards cover " + std::to_string(merged.header.vertexCount) + " of " +
                            std::to_string(merged.header.meshVertices) + " vertices");
    }
    return merged;
}

void checkMatchesMesh(const BakeFile& file, const std::string& fileName, uint64_t meshVertices, uint64_t meshHash,
                      const std::string& meshName) {
    if (file.header.meshVertices != meshVertices) {
        throw BakeFileError("bake file '" + fileName + "' is for a mesh of " + std::to_string(file.header.meshVertices) +
                            " vertices, but '" + meshName + "' has " + std::to_string(meshVertices));
    }
    if (file.header.meshHash != meshHash) {
        throw BakeFileError("bake file '" + fileName + "' was baked for other geometry than '" + meshName + "'");
    }
}

void checkOccluder(const BakeFile& file, const std::string& fileName, const std::vector<uint64_t>& occluderHashes,
                   const std::string& occluderNames) {
    if (std::find(occluderHashes.begin(), occluderHashes.end(), file.header.occluderHash) != occluderHashes.end()) return;
    std::ostringstream hash;
    hash << std::hex << file.header.occluderHash;
    throw BakeFileError("receiver bake '" + fileName + "' was baked under an occluder of geometry hash " + hash.str() +
                        ", which is none of the scene's objects (" + (occluderNames.empty() ? "none" : occluderNames) +
                        "): bake it again with phantom-bake OBJECT --receiver PHANTOM_MESH");
}

std::string describe(const BakeFile& file) {
    const BakeHeader& h = file.header;
    std::ostringstream out;
    out << "phantom bake file, version " << h.version << "\n"
        << "kind: " << (h.kind == 0 ? "object transfer" : "receiver shadow ratios") << "\n"
        << "transfer: " << transferKindName(static_cast<TransferKind>(h.transfer))
        << (h.transfer == static_cast<uint32_t>(TransferKind::Interreflected)
                ? " (" + std::to_string(h.bounces) + " bounces, albedo " + std::to_string(h.albedo) + ")"
                : std::string())
        << "\n"
        << "order: " << h.order << " (" << h.order * h.order << " coefficients)\n"
        << "samples: " << h.samples << " per vertex, " << (h.sampler == 0 ? "stratified" : "random") << ", seed " << h.seed << "\n"
        << "vertices: " << h.vertexCount << " of " << h.meshVertices << " from " << h.firstVertex << " (shard "
        << h.shardIndex << " of " << h.shardCount << ", counted from 0)\n"
        << "floats per vertex: " << h.floatsPerVertex << "\n"
        << std::hex << "mesh hash: " << h.meshHash << (h.occluderHash ? ", occluder hash: " : "") ;
    if (h.occluderHash) out << h.occluderHash;
    out << "\n";
    return out.str();
}

}  // namespace phantom::bake
