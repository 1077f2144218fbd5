// Picking the lighting order: the error of each truncation and the lowest order meeting a target.
#include "engine/sh/lighting_order.h"

#include <gtest/gtest.h>

#include <numbers>

namespace phantom::sh {
namespace {

TEST(LightingOrder, ErrorsShrinkToZeroAtTheBakedOrderAndTheLowestSufficientOrderIsChosen) {
    // Two vertices, 3 bands baked; the band-2 terms are small, the band-1 terms are not.
    const std::vector<float> transfer = {1.0f, 0.5f, 0.0f, 0.2f, 0.001f, 0, 0, 0, 0.002f,
                                         0.8f, -0.3f, 0.1f, 0.0f, 0.0f, 0.003f, 0, 0, 0};
    ShRgb lighting;
    lighting.bands = 3;
    lighting.coefficients.assign(9, glm::dvec3(1.0, 0.5, 0.25));
    const std::vector<OrderError> errors = errorByOrder(transfer, 9, 3, lighting, glm::dvec3(1.0));
    ASSERT_EQ(errors.size(), 3u);
    EXPECT_GT(errors[0].maxError, errors[1].maxError);
    EXPECT_EQ(errors[2].maxError, 0.0);
    // By hand: full radiance of vertex 0 (red) = (1 + .5 + .2 + .001 + .002) / pi; dropping band 2
    // loses .003 / pi of it.
    EXPECT_NEAR(errors[1].maxError, 0.003 / 1.703, 1e-9);
    EXPECT_EQ(lowestOrderMeeting(errors, 1.0 / 255.0), 2);
    EXPECT_EQ(lowestOrderMeeting(errors, 1e-6), 3);
    EXPECT_EQ(lowestOrderMeeting(errors, 1.0), 1);
    const std::vector<glm::dvec3> radiance = vertexRadiance(transfer, 9, lighting, glm::dvec3(1.0), 3);
    EXPECT_NEAR(radiance[0].x, 1.703 / std::numbers::pi, 1e-6);
    EXPECT_THROW(vertexRadiance(transfer, 9, lighting, glm::dvec3(1.0), 4), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::sh
