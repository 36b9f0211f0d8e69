// Skeletons (cpp/types/skeleton*.h, skinning.h, skin_weights.h): forward
// kinematics against rotation matrices written out here, Euler angles in
// every order, interpolation, skinning kernels against a direct sum, the
// type's encoding, retargeting, the bound meshes following the pose, and
// the BVH plug-in (round trip, malformed files naming the line).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "openflipper/core/errors.h"
#include "openflipper/core/file_format_registry.h"
#include "openflipper/core/plugin_manager.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/mesh_build.h"
#include "openflipper/types/mesh_object.h"
#include "openflipper/types/skeleton.h"
#include "openflipper/types/skeleton_binding.h"
#include "openflipper/types/skeleton_codec.h"
#include "openflipper/types/skeleton_pose.h"
#include "openflipper/types/skeleton_retarget.h"
#include "openflipper/types/skin_weights.h"
#include "openflipper/types/skinning.h"

namespace fs = std::filesystem;
using namespace of;

namespace {

const fs::path kData = OF_DATA_DIR;
constexpr double kPi = std::numbers::pi;

using Mat3 = std::array<std::array<double, 3>, 3>;  // [row][col]

Mat3 axis_matrix(int axis, double degrees) {
    const double a = degrees * kPi / 180, c = std::cos(a), s = std::sin(a);
    if (axis == 0) return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
    if (axis == 1) return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
    return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

Mat3 mul(const Mat3& a, const Mat3& b) {
    Mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
    return r;
}

const std::vector<std::array<Channel, 3>> kOrders = {
    {Channel::Xrotation, Channel::Yrotation, Channel::Zrotation}, {Channel::Xrotation, Channel::Zrotation, Channel::Yrotation},
    {Channel::Yrotation, Channel::Xrotation, Channel::Zrotation}, {Channel::Yrotation, Channel::Zrotation, Channel::Xrotation},
    {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}, {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}};

// root (translating, rotating in `order`) -> child at offset (0, 1, 0) -> end site.
void two_joints(SkeletonObject& s, const std::array<Channel, 3>& order) {
    std::vector<Joint> j(2);
    j[0].name = "root";
    j[0].offset = {0.5, 0, 0};
    j[0].channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition, order[0], order[1], order[2]};
    j[1].name = "child";
    j[1].parent = 0;
    j[1].offset = {0, 1, 0};
    j[1].channels = {order[0], order[1], order[2]};
    j[1].end_site = std::array<double, 3>{0, 0, 2};
    s.set_joints(j);
}

void expect_rotation(const double* m, const Mat3& r, double tol = 1e-12) {
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(m[4 * i + k], r[size_t(i)][size_t(k)], tol) << "entry " << i << "," << k;
}

std::unique_ptr<DataObject> load(const fs::path& p) { return FileFormatRegistry::instance().read(p.string()); }

class SkeletonFiles : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (!PluginManager::instance().is_loaded("file_bvh"))
            PluginManager::instance().load_library(std::string(OF_PLUGIN_BUILD_DIR) + "/of_plugin_file_bvh.so");
    }
    void SetUp() override {
        tmp_ = fs::temp_directory_path() / ("of_skeleton_test_" + std::to_string(::getpid()));
        fs::create_directories(tmp_);
    }
    void TearDown() override { fs::remove_all(tmp_); }
    // The FileFormatError's message for bytes written to a file, or "loaded".
    std::string load_message(const std::string& bytes) const {
        std::ofstream(tmp_ / "bad.bvh", std::ios::binary) << bytes;
        try {
            load(tmp_ / "bad.bvh");
        } catch (const FileFormatError& e) {
            return e.what();
        }
        return "loaded";
    }
    fs::path tmp_;
};

const char* kSmallBvh =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT Chest\n"
    "  {\n"
    "    OFFSET 0 1.5 0\n"
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 1 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.04\n"
    "1 2 3 10 20 30 40 50 60\n"
    "4 5 6 -10 -20 -30 -40 -50 -60\n";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
}

}  // namespace

TEST(Skeleton, EveryRotationOrderComposesInChannelOrder) {
    const double angles[3] = {31, -47, 112};
    for (const auto& order : kOrders) {
        SkeletonObject s;
    two_joints(s, order);
        const double row[9] = {1, 2, 3, angles[0], angles[1], angles[2], angles[2], angles[0], angles[1]};
        std::vector<double> world(32);
        pose_row(s, row, world.data());
        const Mat3 r0 = mul(mul(axis_matrix(channel_axis(order[0]), angles[0]), axis_matrix(channel_axis(order[1]), angles[1])),
                            axis_matrix(channel_axis(order[2]), angles[2]));
        const Mat3 r1 = mul(mul(axis_matrix(channel_axis(order[0]), angles[2]), axis_matrix(channel_axis(order[1]), angles[0])),
                            axis_matrix(channel_axis(order[2]), angles[1]));
        expect_rotation(&world[0], r0);
        EXPECT_NEAR(world[3], 1.5, 1e-12);  // offset 0.5 + Xposition 1
        EXPECT_NEAR(world[7], 2, 1e-12);
        EXPECT_NEAR(world[11], 3, 1e-12);
        expect_rotation(&world[16], mul(r0, r1));
        for (int k = 0; k < 3; ++k)  // child at root + R0 * (0, 1, 0)
            EXPECT_NEAR(world[16 + 4 * size_t(k) + 3], world[4 * size_t(k) + 3] + r0[size_t(k)][1], 1e-12);
        const std::string letters = {char('X' + channel_axis(order[0])), char('X' + channel_axis(order[1])),
                                     char('X' + channel_axis(order[2]))};
        EXPECT_EQ(s.rotation_order(1), letters);
    }
}

TEST(Skeleton, EulerAnglesRoundTripInEveryOrder) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> any(-179, 179), middle(-89, 89);
    for (const auto& order : kOrders) {
        for (int i = 0; i < 200; ++i) {
            double in[3] = {any(rng), middle(rng), any(rng)}, out[3];
            if (i == 0) in[1] = 90;  // gimbal lock: only the sum (or difference) of the others is defined
            if (i == 1) in[1] = -90;
            const glm::dquat q = euler_to_quat(order.data(), in, 3);
            quat_to_euler(q, order.data(), out);
            const glm::dquat back = euler_to_quat(order.data(), out, 3);
            EXPECT_NEAR(std::fabs(glm::dot(q, back)), 1.0, 1e-12) << i;
            if (i > 1) {
                for (int k = 0; k < 3; ++k) EXPECT_NEAR(out[k], in[k], 1e-9);
            }
        }
    }
}

TEST(Skeleton, AllFramesEqualEachFrameAndInterpolationHitsFrames) {
    SkeletonObject s;
    two_joints(s, kOrders[4]);
    std::vector<double> v;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-170, 170);
    for (int f = 0; f < 300; ++f)
        for (int c = 0; c < 9; ++c) v.push_back(u(rng));
    s.set_animation("a", Animation(0.01, v));
    const Animation& a = s.require_animation("a");
    std::vector<double> all(300 * 32), one(32), at(32);
    pose_all_frames(s, a, all.data());
    for (size_t f : {size_t(0), size_t(17), size_t(299)}) {
        pose_row(s, v.data() + 9 * f, one.data());
        pose_at_frame(s, a, double(f), at.data());
        for (size_t i = 0; i < 32; ++i) {
            EXPECT_EQ(all[f * 32 + i], one[i]);
            EXPECT_EQ(at[i], one[i]);
        }
    }
    // Halfway between two frames the root sits halfway, and its rotation is
    // the slerp midpoint: the same angle to both neighbours.
    std::vector<double> f0(32), f1(32);
    pose_row(s, v.data() + 9 * 5, f0.data());
    pose_row(s, v.data() + 9 * 6, f1.data());
    pose_at_frame(s, a, 5.5, at.data());
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(at[4 * size_t(k) + 3], 0.5 * (f0[4 * size_t(k) + 3] + f1[4 * size_t(k) + 3]), 1e-12);
    auto angle = [](const double* x, const double* y) {
        double tr = 0;
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 3; ++k) tr += x[4 * i + k] * y[4 * i + k];  // trace(X^T Y)
        return std::acos(std::clamp((tr - 1) / 2, -1.0, 1.0));
    };
    EXPECT_NEAR(angle(at.data(), f0.data()), angle(at.data(), f1.data()), 1e-9);
    EXPECT_NEAR(angle(at.data(), f0.data()) * 2, angle(f0.data(), f1.data()), 1e-9);
}

TEST(Skeleton, BadDataIsRefusedNamingIt) {
    SkeletonObject s;
    std::vector<Joint> j(2);
    j[0].name = "a";
    j[1].name = "b";
    j[1].parent = 1;
    EXPECT_THROW(s.set_joints(j), InvalidInput);
    j[1].parent = 0;
    j[1].channels = {Channel::Xrotation};
    s.set_joints(j);
    s.set_animation("x", Animation(0.1, {1, 2, 3}));
    EXPECT_EQ(s.n_frames("x"), 3u);
    EXPECT_THROW(s.set_animation("y", Animation(-0.1, {1})), InvalidInput);
    EXPECT_THROW(s.set_animation("y", Animation(0.1, {NAN})), InvalidInput);
    EXPECT_THROW(s.set_pose({"x", 2.5}), InvalidInput);
    EXPECT_THROW(s.set_pose({"nope", 0}), InvalidInput);
    try {
        s.require_animation("nope");
        FAIL();
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
    }
}

TEST(Skinning, KernelsMatchADirectSumAndRigidMotion) {
    // Two joints, one vertex fully on each and one shared: LBS is the weighted
    // sum of the two rigid images; DQS moves a vertex on one joint rigidly.
    SkeletonObject s;
    two_joints(s, kOrders[0]);
    std::vector<double> bind(32), pose(32);
    pose_row(s, nullptr, bind.data());
    const double row[9] = {0.1, 0.2, 0.3, 10, 20, 30, 40, -50, 60};
    pose_row(s, row, pose.data());
    const std::vector<double> S = skinning_matrices(pose.data(), bind.data(), 2);
    const std::vector<double> pts = {0.3, 0.7, -0.2, 0.1, 1.4, 0.5, -0.4, 1.0, 0.2};
    const std::vector<int32_t> joints = {0, 1, 1, 0, 0, 1};
    const std::vector<double> w = {1, 0, 1, 0, 0.3, 0.7};
    std::vector<double> lbs(9), dqs(9);
    linear_blend_skinning(pts.data(), 3, joints.data(), w.data(), 2, S.data(), lbs.data());
    dual_quaternion_skinning(pts.data(), 3, joints.data(), w.data(), 2, S.data(), 2, dqs.data());
    auto apply = [&](int j, const double* p, int r) {
        const double* m = &S[12 * size_t(j)];
        return m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
    };
    for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(lbs[size_t(r)], apply(0, &pts[0], r), 1e-12);
        EXPECT_NEAR(lbs[3 + size_t(r)], apply(1, &pts[3], r), 1e-12);
        EXPECT_NEAR(lbs[6 + size_t(r)], 0.3 * apply(0, &pts[6], r) + 0.7 * apply(1, &pts[6], r), 1e-12);
        EXPECT_NEAR(dqs[size_t(r)], lbs[size_t(r)], 1e-12);
        EXPECT_NEAR(dqs[3 + size_t(r)], lbs[3 + size_t(r)], 1e-12);
    }
    // S carries each joint's bind position onto its posed position.
    for (int j = 0; j < 2; ++j) {
        const double p[3] = {bind[16 * size_t(j) + 3], bind[16 * size_t(j) + 7], bind[16 * size_t(j) + 11]};
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(apply(j, p, r), pose[16 * size_t(j) + 4 * size_t(r) + 3], 1e-12);
    }
}

TEST(Skinning, ComputedWeightsFollowTheNearestBones) {
    SkeletonObject s;
    two_joints(s, kOrders[0]);
    std::vector<double> world(32);
    pose_row(s, nullptr, world.data());
    // Bones: root (0.5,0,0)->(0.5,1,0) moves with the root, child (0.5,1,0)->(0.5,1,2) with the child.
    const std::vector<double> pts = {0.6, 0.1, 0, 0.6, 1.0, 1.9, 0.6, 1.0, 0.0, 0.5, 1.0, 0.0};
    const SkinWeights w = compute_skin_weights(s, world.data(), pts.data(), 4, 4, 1.0);
    ASSERT_EQ(w.influences, 2u);  // capped at the joint count
    EXPECT_EQ(w.joints[0], 0);
    EXPECT_GT(w.weights[0], 0.99);
    EXPECT_EQ(w.joints[2], 1);
    EXPECT_GT(w.weights[2], 0.99);
    EXPECT_NEAR(w.weights[4], 0.5, 1e-12);  // equidistant from both bones
    EXPECT_NEAR(w.weights[6], 0.5, 1e-12);  // on the joint itself
    for (size_t v = 0; v < 4; ++v) EXPECT_NEAR(w.weights[2 * v] + w.weights[2 * v + 1], 1.0, 1e-15);

    const double dense[6] = {0, 2, 1, 1, 0, 0};
    const SkinWeights d = weights_from_dense(dense, 2, 2);
    EXPECT_EQ(d.influences, 2u);
    EXPECT_EQ(d.joints[0], 1);
    EXPECT_EQ(d.weights[0], 1.0);
    EXPECT_EQ(d.weights[2], 0.5);
    EXPECT_THROW(weights_from_dense(dense, 3, 2), InvalidInput);  // vertex 2 has no weight
}

TEST(Skeleton, EncodingRoundTripsAndSlotsAssign) {
    SkeletonObject s;
    two_joints(s, kOrders[5]);
    s.set_name("walker");
    s.set_animation("walk", Animation(0.02, std::vector<double>(9 * 4, 1.25)));
    s.set_animation("run", Animation(0.01, std::vector<double>(9 * 2, -3.5)));
    s.set_pose({"run", 0.5});
    auto back = decode_skeleton(encode_skeleton(s));
    EXPECT_EQ(back->joint_names(), s.joint_names());
    EXPECT_EQ(back->channels(), s.channels());
    EXPECT_EQ(back->pose(), s.pose());
    ASSERT_EQ(back->animations().size(), 2u);
    EXPECT_EQ(back->animations()[1].first, "run");
    EXPECT_EQ(back->require_animation("walk").values(), s.require_animation("walk").values());
    EXPECT_EQ(back->require_animation("run").frame_time, 0.01);
    EXPECT_TRUE(back->has_end_site(1));
    EXPECT_FALSE(back->has_end_site(0));
    EXPECT_EQ(skeleton_info(s).at("joints"), Scalar(int64_t(2)));

    EncodedObject e = encode_skeleton(s);
    e.arrays["offsets"] = NdArray::copy_of(s.offsets_data(), {1, 3});
    EXPECT_THROW(decode_skeleton(e), InvalidInput);

    const double offsets[6] = {1, 2, 3, 4, 5, 6};
    assign_skeleton_array(s, "rest_offsets", NdArray::copy_of(offsets, {2, 3}));
    EXPECT_EQ(s.offsets_data()[5], 6.0);
    EXPECT_THROW(assign_skeleton_array(s, "rest_offsets", NdArray::copy_of(offsets, {3, 2})), InvalidInput);
    EXPECT_THROW(assign_skeleton_array(s, "nope", NdArray::copy_of(offsets, {2, 3})), InvalidInput);
}

TEST(Skeleton, RetargetCarriesRotationsAcrossRotationOrders) {
    SkeletonObject src;
    two_joints(src, kOrders[5]);  // ZYX
    SkeletonObject dst;
    two_joints(dst, kOrders[4]);  // ZXY
    std::vector<Joint> j = dst.joints();
    j[0].name = "hips";
    j[1].offset = {0, 2, 0};  // twice as long
    dst.set_joints(j);
    std::vector<double> v = {1, 2, 3, 10, 20, 30, 40, 50, 60, -1, 0, 1, -100, 80, 5, 170, -30, 45};
    src.set_animation("take", Animation(0.05, v));
    RetargetOptions o;
    EXPECT_THROW(retarget(src, "take", dst, o), InvalidInput);  // 'root' is not in dst
    o.joint_map = {{"root", "hips"}};
    const Animation a = retarget(src, "take", dst, o);
    ASSERT_EQ(a.n_frames(9), 2u);
    std::vector<double> ws(32), wd(32);
    for (size_t f = 0; f < 2; ++f) {
        pose_row(src, v.data() + 9 * f, ws.data());
        pose_row(dst, a.values().data() + 9 * f, wd.data());
        for (int jt = 0; jt < 2; ++jt)
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) EXPECT_NEAR(wd[16 * size_t(jt) + 4 * size_t(r) + size_t(c)], ws[16 * size_t(jt) + 4 * size_t(r) + size_t(c)], 1e-9);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.values()[9 * f + size_t(k)], 2.0 * v[9 * f + size_t(k)], 1e-12);  // scaled by the size ratio
    }
    j = dst.joints();
    j[1].parent = -1;
    dst.set_joints(j);
    EXPECT_THROW(retarget(src, "take", dst, o), InvalidInput);  // topology differs
}

TEST(Skeleton, BoundMeshesFollowThePoseAndItsUndo) {
    Scene scene;
    auto skel = std::make_unique<SkeletonObject>();
    two_joints(*skel, kOrders[0]);
    MeshArrays arrays;
    arrays.points = {0.6, 0.1, 0, 0.6, 1.0, 1.9, 0.4, 1.1, 1.5};
    arrays.face_indices = {0, 1, 2};
    arrays.face_offsets = {0, 3};
    const ObjectId mesh_id = scene.add(std::unique_ptr<DataObject>(build_triangle_mesh(arrays)));
    SkeletonObject& s = *skel;
    s.set_animation("take", Animation(0.1, {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 3, 90, 0, 0, 0, 0, 45}));
    const ObjectId skel_id = scene.add(std::move(skel));
    auto& mesh = *as_triangle_mesh(&scene.object(mesh_id));
    const std::vector<double> rest = mesh_points(mesh);
    const SkinWeights w = compute_skin_weights(s, current_transforms(s).data(), rest.data(), 3, 2, 1.0);
    s.bindings().push_back(make_binding(s, mesh, w, SkinningMethod::Linear));
    follow_pose(scene, s);
    follow_pose(scene, s);  // once per scene

    scene.backups().apply(s, "test", UpdateType::Geometry, [](DataObject& work) { as_skeleton(&work)->set_pose({"take", 1}); });
    std::vector<double> pose = current_transforms(s), bind(32);
    pose_row(s, nullptr, bind.data());
    const std::vector<double> S = skinning_matrices(pose.data(), bind.data(), 2);
    std::vector<double> expected(9);
    linear_blend_skinning(rest.data(), 3, w.joints.data(), w.weights.data(), 2, S.data(), expected.data());
    const std::vector<double> posed = mesh_points(mesh);
    for (size_t i = 0; i < 9; ++i) EXPECT_NEAR(posed[i], expected[i], 1e-12);
    EXPECT_GT(std::fabs(posed[0] - rest[0]) + std::fabs(posed[1] - rest[1]), 0.5);

    scene.backups().undo(scene.object(skel_id));
    EXPECT_EQ(as_skeleton(&scene.object(skel_id))->pose().animation, "");
    const std::vector<double> back = mesh_points(mesh);
    for (size_t i = 0; i < 9; ++i) EXPECT_NEAR(back[i], rest[i], 1e-12);
}

TEST_F(SkeletonFiles, SharedFilesLoadWithTheirCounts) {
    struct Case {
        const char* file;
        size_t joints, channels, frames;
        double frame_time;
    };
    for (const Case& c : {Case{"01_01.bvh", 31, 96, 2752, 0.0083333}, Case{"Boxing_Toes.bvh", 21, 66, 3070, 0.01},  // says 3069: all lines kept
                          Case{"test_mocapbank.bvh", 19, 60, 455, 0.033333}}) {
        auto obj = load(kData / "animation" / c.file);
        const SkeletonObject* s = as_skeleton(obj.get());
        ASSERT_TRUE(s) << c.file;
        EXPECT_EQ(s->n_joints(), c.joints) << c.file;
        EXPECT_EQ(s->n_channels(), c.channels) << c.file;
        EXPECT_EQ(s->n_frames("take"), c.frames) << c.file;
        EXPECT_EQ(s->require_animation("take").frame_time, c.frame_time) << c.file;
        EXPECT_EQ(s->pose().animation, "");

        // Written and read back: the same doubles, bit for bit.
        FileFormatRegistry::instance().write(*s, (tmp_ / "out.bvh").string());
        auto again = load(tmp_ / "out.bvh");
        const SkeletonObject* t = as_skeleton(again.get());
        EXPECT_EQ(t->joint_names(), s->joint_names());
        EXPECT_EQ(t->channels(), s->channels());
        EXPECT_EQ(std::vector<double>(t->offsets_data(), t->offsets_data() + 3 * t->n_joints()),
                  std::vector<double>(s->offsets_data(), s->offsets_data() + 3 * s->n_joints()));
        EXPECT_EQ(t->require_animation("take").values(), s->require_animation("take").values()) << c.file;
        EXPECT_EQ(t->require_animation("take").frame_time, c.frame_time);
    }
}

TEST_F(SkeletonFiles, TheSmallFileReadsAndNamesWithBlanksSurvive) {
    EXPECT_EQ(load_message(kSmallBvh), "loaded");
    auto obj = load(tmp_ / "bad.bvh");
    const SkeletonObject& s = *as_skeleton(obj.get());
    EXPECT_EQ(s.rotation_order(0), "ZXY");
    EXPECT_EQ(s.require_animation("take").values()[17], -60.0);
    EXPECT_TRUE(s.has_end_site(1));
    // A name with blanks, and its brace on the same line.
    EXPECT_EQ(load_message(replaced(kSmallBvh, "JOINT Chest\n  {", "JOINT Upper Chest {")), "loaded");
    auto spaced = load(tmp_ / "bad.bvh");
    EXPECT_EQ(as_skeleton(spaced.get())->joint_name(1), "Upper Chest");
}

TEST_F(SkeletonFiles, MalformedFilesNameTheLine) {
    struct Case {
        std::string bytes, expect;
    };
    const std::string s = kSmallBvh;
    const Case cases[] = {
        {replaced(s, "  }\n}\n", "  }\n"), "line 15: MOTION inside joint 'Hips' (opened on line 2): a '}' is missing"},                        // a '}' missing
        {replaced(s, "  }\n}\n", "  }\n}\n}\n"), "line 16: '}' without a matching '{'"},                  // one too many
        {replaced(s, "JOINT Chest\n  {", "JOINT Chest\n"), "line 8: expected '{' after joint 'Chest'"},   // brace missing
        {replaced(s, "CHANNELS 3 Zrotation", "CHANNELS 3 Wrotation"), "line 9: unknown channel name 'Wrotation'"},
        {replaced(s, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 4 Zrotation Xrotation Yrotation"),
         "line 9: CHANNELS 4 lists 3 channel names"},
        {replaced(s, "4 5 6 -10 -20 -30 -40 -50 -60", "4 5 6 -10 -20 -30 -40 -50"), "line 20: frame 1 has 8 values, the hierarchy has 9 channels"},
        {replaced(s, "1 2 3 10 20 30 40 50 60", "1 2 3 10 20 30 40 50 60 70"), "line 19: frame 0 has 10 values, the hierarchy has 9 channels"},
        {replaced(s, "Frame Time: 0.04", "Frame Time: -0.04"), "line 18: negative frame time -0.04"},
        {replaced(s, "Frame Time: 0.04", "Frame Time: 0"), "line 18: the frame time must be positive"},
        {replaced(s, "-40 -50 -60", "-40 x -60"), "line 20: frame 1: 'x' is not a finite number"},
        {replaced(s, "OFFSET 0 1.5 0", "OFFSET 0 1.5"), "line 9: OFFSET: expected a finite number, found 'CHANNELS'"},
        {replaced(s, "HIERARCHY", "HIERARCH"), "line 1: not a BVH file"},
        {s.substr(0, s.find("MOTION")), "the file ends without a MOTION section"},
        {s.substr(0, s.find("  }\n}\n")), "the file ends inside joint 'Chest' (opened on line 6): a '}' is missing"},
        {replaced(s, "Frames: 2", "Frames: two"), "line 17: Frames: needs a count"},
    };
    for (const Case& c : cases) {
        const std::string msg = load_message(c.bytes);
        EXPECT_NE(msg.find(c.expect), std::string::npos) << "got: " << msg << "\nexpected: " << c.expect;
        EXPECT_NE(msg.find("bad.bvh"), std::string::npos) << msg;
    }
}
