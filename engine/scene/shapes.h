// Meshes built in code for the conformance scenes and the benches, in world space (y up), every
// triangle wound counter-clockwise seen from outside.
#pragma once

#include "engine/scene/mesh.h"

#include <glm/vec3.hpp>

namespace phantom::scene {

// A square in the y = 0 plane, 2 x halfExtent wide, facing +y (normals included).
Mesh floorMesh(float halfExtent);

// A closed box sharing its 8 corners between faces (what a shadow caster needs), no normals.
Mesh boxMesh(const glm::vec3& lo, const glm::vec3& hi);

// A flat-shaded box: four vertices and one normal per face, so faces do not share vertices.
Mesh flatBoxMesh(const glm::vec3& lo, const glm::vec3& hi);

// A UV sphere: rings - 1 rings of `segments` vertices between two pole vertices, welded (closed),
// with radial normals; 2 x segments x (rings - 1) triangles.
Mesh uvSphere(const glm::vec3& centre, float radius, int rings, int segments);

}  // namespace phantom::scene
