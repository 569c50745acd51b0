/* Robots from URDF through the C ABI (mr_robot_*): every malformed file is rejected with
 * MR_STATUS_INVALID_ARGUMENT, a one-line message and nothing written; a small robot's
 * parts equal values computed by hand; the getters' statuses, buffer checks and the model
 * built from a robot. MR_URDF_DIR names fixtures/robots/urdf (ctest sets it; without it
 * the path is taken relative to the repository root). The Pinocchio comparison of these
 * numbers is the capi column of the conformance suite (fixtures/urdf/). C99. */
#include <stdlib.h>

#include "test_util.h"

static const char *const MALFORMED[] = {
    "base_not_found",
    "cad_inertia_strict",
    "cycle",
    "duplicate_joint",
    "duplicate_link",
    "empty",
    "entity_expansion",
    "floating_on_path",
    "inertia_indefinite_products",
    "inertia_missing_entry",
    "inertia_not_psd",
    "inertia_triangle",
    "inertial_without_mass",
    "infinite_inertia",
    "infinite_upper",
    "joint_without_child",
    "limit_without_effort",
    "limit_without_velocity",
    "link_without_name",
    "lower_above_upper",
    "masses_overflow",
    "mimic_on_path",
    "nan_mass",
    "nan_rpy",
    "negative_mass",
    "negative_velocity",
    "nest_65_deep",
    "no_links",
    "no_robot_root",
    "non_number_xyz",
    "not_xml",
    "number_padded_figure_space",
    "number_padded_nbsp",
    "origins_overflow",
    "planar_on_path",
    "prismatic_without_limit",
    "revolute_without_limit",
    "several_leaves",
    "several_roots",
    "tip_is_base",
    "tip_not_below_base",
    "tip_not_found",
    "truncated",
    "two_parents",
    "unknown_child",
    "unknown_joint_type",
    "unknown_parent",
    "xml_char_ref_1",
    "xml_control_character",
    "xml_doctype_inside_element",
    "xml_doctype_lowercase",
    "xml_nul_character",
    "xml_raw_amp_in_attribute",
    "xml_raw_lt_in_attribute",
    "xml_two_roots",
    "xml_unclosed_comment",
    "xml_undeclared_prefix",
    "xml_unknown_entity",
    "xyz_two_numbers",
    "zero_axis",
};

/* The files loaded with an explicit base or tip (named in their first-line comment). */
static void options_of(const char *name, const char **base, const char **tip) {
    *base = NULL;
    *tip = NULL;
    if (strcmp(name, "base_not_found") == 0) *base = "pedestal";
    if (strcmp(name, "tip_not_found") == 0) *tip = "hand";
    if (strcmp(name, "tip_not_below_base") == 0) {
        *base = "b";
        *tip = "c";
    }
}

static const char *urdf_dir(void) {
    const char *d = getenv("MR_URDF_DIR");
    return d != NULL ? d : "fixtures/robots/urdf";
}

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    char *text;
    long len;
    if (f == NULL) return NULL;
    if (fseek(f, 0, SEEK_END) != 0 || (len = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return NULL;
    }
    text = (char *)malloc((size_t)len + 1);
    if (text != NULL) {
        size_t got = fread(text, 1, (size_t)len, f);
        text[got] = '\0';
    }
    fclose(f);
    return text;
}

static void test_malformed(void) {
    size_t k, count = sizeof MALFORMED / sizeof MALFORMED[0];
    char path[512];
    CHECK(count >= 30);
    for (k = 0; k < count; ++k) {
        const char *base, *tip;
        char *text;
        mr_robot *robot = (mr_robot *)&path; /* any non-NULL value: must stay unchanged */
        options_of(MALFORMED[k], &base, &tip);
        snprintf(path, sizeof path, "%s/malformed/%s.urdf", urdf_dir(), MALFORMED[k]);
        CHECK_STATUS(mr_robot_from_urdf_file(path, base, tip, &robot),
                     MR_STATUS_INVALID_ARGUMENT);
        CHECK(robot == (mr_robot *)&path);
        CHECK(strncmp(mr_last_error(), "RobotFromURDF: ", 15) == 0);
        CHECK(strchr(mr_last_error(), '\n') == NULL);
        text = read_file(path);
        CHECK(text != NULL);
        if (text == NULL) continue;
        CHECK_STATUS(mr_robot_from_urdf(text, base, tip, &robot), MR_STATUS_INVALID_ARGUMENT);
        CHECK(robot == (mr_robot *)&path);
        free(text);
    }
    {
        mr_robot *robot = NULL;
        CHECK_STATUS(mr_robot_from_urdf(NULL, NULL, NULL, &robot), MR_STATUS_NULL_POINTER);
        CHECK_STATUS(mr_robot_from_urdf("<robot/>", NULL, NULL, NULL), MR_STATUS_NULL_POINTER);
        CHECK_STATUS(mr_robot_from_urdf("<robot name=\"\xff\"/>", NULL, NULL, &robot),
                     MR_STATUS_INVALID_ARGUMENT);
        CHECK_MESSAGE_HAS("not valid UTF-8");
        CHECK_STATUS(mr_robot_from_urdf_file("no/such/file.urdf", NULL, NULL, &robot),
                     MR_STATUS_INVALID_ARGUMENT);
        CHECK_MESSAGE_HAS("no/such/file.urdf");
        CHECK(robot == NULL);
    }
}

/* one_dof.urdf: joint "pivot" at (0, 0, 1) with yaw 0.3, axis x; the rod's centre of mass
 * at (0, 0, -0.4) in its frame, inertia diag(0.064, 0.064, 0.001) rolled by 0.1, 1.2 kg;
 * the tip 0.8 below the joint. */
static void test_one_dof_by_hand(void) {
    char path[512], name[16];
    mr_robot *robot = NULL;
    mr_model *model = NULL;
    size_t n = 0, len = 0;
    double c = cos(0.3), s = sin(0.3), cr = cos(0.1), sr = sin(0.1);
    double m[16], sl[6], bl[6], ml[32], gl[36], g[3], lo[1], up[1], vel[1], eff[1];
    double want_m[16] = {c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0.2, 1};
    double want_s[6] = {c, s, 0, -s, c, 0};
    double want_g[3] = {0, 0, -9.81};
    double want_gl[36] = {0};
    double blist_check[6], minv[16], ad[36], t1[16], t2[16], theta = 0.7;
    mr_joint_type types[1];
    size_t i, j;
    snprintf(path, sizeof path, "%s/one_dof.urdf", urdf_dir());
    CHECK_OK(mr_robot_from_urdf_file(path, NULL, NULL, &robot));
    if (robot == NULL) return;
    CHECK_OK(mr_robot_dof(robot, &n));
    CHECK(n == 1);
    CHECK_OK(mr_robot_m(robot, m, 16));
    CHECK_CLOSE(m, want_m, 16, 1e-15);
    CHECK_OK(mr_robot_slist(robot, sl, 6));
    CHECK_CLOSE(sl, want_s, 6, 1e-15);
    CHECK_OK(mr_robot_mlist(robot, ml, 32));
    want_m[14] = 0.6;
    CHECK_CLOSE(ml, want_m, 16, 1e-15);
    CHECK(fabs(ml[16 + 14] + 0.4) < 1e-15 && ml[16] == 1 && ml[16 + 5] == 1 && ml[16 + 10] == 1);
    /* I = Rx(0.1) diag(0.064, 0.064, 0.001) Rx(0.1)^T, then m I3 (6x6 column-major). */
    want_gl[0] = 0.064;
    want_gl[7] = 0.064 * cr * cr + 0.001 * sr * sr;
    want_gl[8] = (0.064 - 0.001) * cr * sr;
    want_gl[13] = want_gl[8];
    want_gl[14] = 0.064 * sr * sr + 0.001 * cr * cr;
    want_gl[21] = want_gl[28] = want_gl[35] = 1.2;
    CHECK_OK(mr_robot_glist(robot, gl, 36));
    CHECK_CLOSE(gl, want_gl, 36, 1e-15);
    CHECK_OK(mr_robot_g(robot, g, 3));
    CHECK_CLOSE(g, want_g, 3, 0);
    CHECK_OK(mr_robot_limits(robot, lo, up, vel, eff, 1));
    CHECK(lo[0] == -2.5 && up[0] == 2.8 && vel[0] == 5 && eff[0] == 20);
    CHECK_OK(mr_robot_types(robot, types, 1));
    CHECK(types[0] == MR_JOINT_REVOLUTE);
    CHECK_OK(mr_robot_joint_name(robot, 0, NULL, 0, &len));
    CHECK(len == 5);
    CHECK_OK(mr_robot_joint_name(robot, 0, name, sizeof name, &len));
    CHECK(strcmp(name, "pivot") == 0);
    CHECK_OK(mr_robot_name(robot, name, sizeof name, &len));
    CHECK(strcmp(name, "one_dof") == 0 && len == 7);
    CHECK_OK(mr_robot_base(robot, name, sizeof name, &len));
    CHECK(strcmp(name, "base") == 0);
    CHECK_OK(mr_robot_tip(robot, name, sizeof name, &len));
    CHECK(strcmp(name, "bob") == 0);

    /* Blist = Ad(M^-1) Slist (Eq. 4.16). */
    CHECK_OK(mr_robot_blist(robot, bl, 6));
    CHECK_OK(mr_trans_inv(m, minv));
    CHECK_OK(mr_adjoint(minv, ad));
    for (i = 0; i < 6; ++i) {
        blist_check[i] = 0;
        for (j = 0; j < 6; ++j) blist_check[i] += ad[j * 6 + i] * sl[j];
    }
    CHECK_CLOSE(bl, blist_check, 6, 1e-15);

    /* The model agrees with the reference-shaped call. */
    CHECK_OK(mr_robot_model(robot, &model));
    CHECK(model != NULL);
    if (model != NULL) {
        CHECK_OK(mr_model_fkin_space(model, &theta, 1, t1));
        CHECK_OK(mr_fkin_space(m, sl, 6, 1, &theta, 1, t2));
        CHECK_CLOSE(t1, t2, 16, 1e-15);
        mr_model_free(model);
    }
    mr_robot_free(robot);
}

static void test_getter_statuses(void) {
    char path[512], small[3];
    mr_robot *robot = NULL;
    mr_model *model = NULL;
    double buf[64], lo[7], up[7];
    size_t n = 0, len = 12345;
    mr_joint_type types[8];
    snprintf(path, sizeof path, "%s/continuous.urdf", urdf_dir());
    CHECK_OK(mr_robot_from_urdf_file(path, NULL, NULL, &robot));
    if (robot == NULL) return;
    CHECK_OK(mr_robot_dof(robot, &n));
    CHECK(n == 4);
    /* Continuous joints: unbounded positions; one without <limit>: unbounded velocity. */
    CHECK_OK(mr_robot_limits(robot, lo, up, NULL, NULL, 4));
    CHECK(isinf(lo[0]) && lo[0] < 0 && isinf(up[0]) && up[0] > 0);
    CHECK(lo[1] == -1.7 && up[1] == 1.7 && isinf(lo[3]));
    CHECK_OK(mr_robot_limits(robot, NULL, NULL, lo, up, 4));
    CHECK(isinf(lo[0]) && isinf(up[0]) && lo[3] == 6 && up[3] == 5);
    CHECK_OK(mr_robot_types(robot, types, 8));
    CHECK(types[0] == MR_JOINT_CONTINUOUS && types[1] == MR_JOINT_REVOLUTE &&
          types[3] == MR_JOINT_CONTINUOUS);

    /* Too small: nothing written. */
    fill(buf, 64, SENTINEL);
    CHECK_STATUS(mr_robot_slist(robot, buf, 23), MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_MESSAGE_HAS("needs room for 24 doubles");
    CHECK_UNTOUCHED(buf, 64);
    CHECK_STATUS(mr_robot_mlist(robot, buf, 64), MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_STATUS(mr_robot_glist(robot, buf, 64), MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_STATUS(mr_robot_m(robot, buf, 15), MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_STATUS(mr_robot_limits(robot, buf, NULL, NULL, NULL, 3), MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_STATUS(mr_robot_limits(robot, buf, buf + 2, NULL, NULL, 4), MR_STATUS_INVALID_ARGUMENT);
    CHECK_UNTOUCHED(buf, 64);
    CHECK_STATUS(mr_robot_types(robot, types, 3), MR_STATUS_BUFFER_TOO_SMALL);
    CHECK_STATUS(mr_robot_slist(robot, NULL, 24), MR_STATUS_NULL_POINTER);
    memset(small, 'x', sizeof small);
    CHECK_STATUS(mr_robot_name(robot, small, sizeof small, &len), MR_STATUS_BUFFER_TOO_SMALL);
    CHECK(small[0] == 'x' && len == 12345);
    CHECK_STATUS(mr_robot_name(robot, NULL, 4, &len), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_robot_name(robot, small, sizeof small, NULL), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_robot_joint_name(robot, 4, NULL, 0, &len), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("joint = 4 but the robot has 4 joints");
    CHECK(len == 12345);

    /* NULL robot. */
    CHECK_STATUS(mr_robot_dof(NULL, &n), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_robot_m(NULL, buf, 16), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_robot_model(NULL, &model), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_robot_model(robot, NULL), MR_STATUS_NULL_POINTER);
    CHECK(model == NULL);
    mr_robot_free(robot);
    mr_robot_free(NULL);
}

static void test_real_robots(void) {
    char path[512];
    mr_robot *robot = NULL;
    mr_model *model = NULL;
    size_t n = 0;
    double q[7] = {0.1, -0.4, 0.3, -1.2, 0.2, 1.1, -0.5};
    double m[16], sl[42], t1[16], t2[16];
    snprintf(path, sizeof path, "%s/panda.urdf", urdf_dir());
    CHECK_STATUS(mr_robot_from_urdf_file(path, NULL, NULL, &robot), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("give the tip link");
    CHECK_OK(mr_robot_from_urdf_file(path, NULL, "panda_hand_tcp", &robot));
    if (robot == NULL) return;
    CHECK_OK(mr_robot_dof(robot, &n));
    CHECK(n == 7);
    CHECK_OK(mr_robot_m(robot, m, 16));
    CHECK_OK(mr_robot_slist(robot, sl, 42));
    CHECK_OK(mr_robot_model(robot, &model));
    if (model != NULL) {
        CHECK_OK(mr_model_fkin_space(model, q, 7, t1));
        CHECK_OK(mr_fkin_space(m, sl, 6, 7, q, 7, t2));
        CHECK_CLOSE(t1, t2, 16, 1e-14);
        mr_model_free(model);
    }
    mr_robot_free(robot);
}

/* An arm with a link whose inertia is not physical (TIAGo's base_antenna_left_link:
 * principal moments -3.53e-8, 3.50e-8, 9.09e-8) fixed to the chain body "arm", and the same
 * inertia on a link fixed to the base, which carries no dynamics. */
#define BAD_INERTIA                                                                      \
    "<inertial><mass value=\"0.001\"/><inertia ixx=\"-3.53e-8\" ixy=\"0\" ixz=\"0\" "          \
    "iyy=\"3.50e-8\" iyz=\"0\" izz=\"9.09e-8\"/></inertial>"
#define ANTENNA_DOC(ARM_ANTENNA)                                                              \
    "<robot name=\"r\">\n"                                                                     \
    "  <link name=\"base\"/>\n"                                                                \
    "  <link name=\"base_antenna\">" BAD_INERTIA "</link>\n"                                   \
    "  <link name=\"arm\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" "        \
    "ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>\n"                        \
    "  <link name=\"arm_antenna\">" ARM_ANTENNA "</link>\n"                                    \
    "  <joint name=\"fa\" type=\"fixed\"><parent link=\"base\"/><child "                       \
    "link=\"base_antenna\"/></joint>\n"                                                        \
    "  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>"        \
    "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n" \
    "  <joint name=\"fb\" type=\"fixed\"><parent link=\"arm\"/><child "                        \
    "link=\"arm_antenna\"/></joint>\n"                                                         \
    "</robot>\n"
/* The antenna fixed to the base carries no dynamics; the one fixed to the arm does. */
static const char BASE_ONLY[] = ANTENNA_DOC("");
static const char ANTENNA[] = ANTENNA_DOC(BAD_INERTIA);

static void test_options(void) {
    mr_urdf_options o;
    mr_robot *robot = NULL;
    mr_robot *const sentinel = (mr_robot *)&o;
    double gl[36];
    size_t n = 0;
    char path[512];
    CHECK_STATUS(mr_urdf_options_default(NULL), MR_STATUS_NULL_POINTER);
    memset(&o, 0x5a, sizeof o);
    CHECK_OK(mr_urdf_options_default(&o));
    CHECK(o.struct_size == sizeof(mr_urdf_options) && o.base == NULL && o.tip == NULL &&
          o.inertia == MR_INERTIA_STRICT && MR_INERTIA_AS_IS == 1 && MR_INERTIA_STRICT == 0);

    /* The base antenna carries no dynamics: it loads by default. */
    o.tip = "arm_antenna";
    CHECK_OK(mr_robot_from_urdf_opts(BASE_ONLY, &o, &robot));
    mr_robot_free(robot);
    robot = NULL;
    CHECK_OK(mr_robot_from_urdf(BASE_ONLY, NULL, "arm_antenna", &robot));
    mr_robot_free(robot);

    /* On the chain body: strict is the error naming the link, as_is loads it as written. */
    robot = sentinel;
    CHECK_STATUS(mr_robot_from_urdf_opts(ANTENNA, &o, &robot), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("<link name=\"arm_antenna\"> (line 5): inertia is not positive semi-definite");
    CHECK(robot == sentinel);
    CHECK_STATUS(mr_robot_from_urdf(ANTENNA, NULL, "arm_antenna", &robot),
                 MR_STATUS_INVALID_ARGUMENT);
    o.inertia = MR_INERTIA_AS_IS;
    robot = NULL;
    CHECK_OK(mr_robot_from_urdf_opts(ANTENNA, &o, &robot));
    if (robot != NULL) {
        CHECK_OK(mr_robot_dof(robot, &n));
        CHECK(n == 1);
        CHECK_OK(mr_robot_glist(robot, gl, 36));
        CHECK(fabs(gl[0] - (0.1 - 3.53e-8)) < 1e-15 && fabs(gl[21] - 1.001) < 1e-15);
        mr_robot_free(robot);
    }
    /* NULL options: the defaults (strict, root link, single leaf: here two). */
    robot = sentinel;
    CHECK_STATUS(mr_robot_from_urdf_opts(ANTENNA, NULL, &robot), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("give the tip link");
    CHECK(robot == sentinel);

    /* Values the options do not define: invalid_argument, nothing written. */
    o.inertia = 2;
    CHECK_STATUS(mr_robot_from_urdf_opts(ANTENNA, &o, &robot), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("options.inertia = 2");
    o.inertia = -1;
    CHECK_STATUS(mr_robot_from_urdf_opts(ANTENNA, &o, &robot), MR_STATUS_INVALID_ARGUMENT);
    o.inertia = MR_INERTIA_AS_IS;
    o.struct_size = sizeof(mr_urdf_options) - 1;
    CHECK_STATUS(mr_robot_from_urdf_opts(ANTENNA, &o, &robot), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("struct_size");
    o.struct_size = 0;
    CHECK_STATUS(mr_robot_from_urdf_file_opts("x.urdf", &o, &robot), MR_STATUS_INVALID_ARGUMENT);
    CHECK(robot == sentinel);
    o.struct_size = sizeof(mr_urdf_options);
    o.base = "\xff";
    CHECK_STATUS(mr_robot_from_urdf_opts(ANTENNA, &o, &robot), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("not valid UTF-8");
    o.base = NULL;
    CHECK_STATUS(mr_robot_from_urdf_opts(NULL, &o, &robot), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_robot_from_urdf_opts(ANTENNA, &o, NULL), MR_STATUS_NULL_POINTER);
    CHECK(robot == sentinel);

    /* The file form, and paths that are not regular files (never blocking). */
    o.tip = NULL;
    o.inertia = MR_INERTIA_STRICT;
    snprintf(path, sizeof path, "%s/one_dof.urdf", urdf_dir());
    robot = NULL;
    CHECK_OK(mr_robot_from_urdf_file_opts(path, &o, &robot));
    CHECK(robot != NULL);
    mr_robot_free(robot);
    robot = sentinel;
    CHECK_STATUS(mr_robot_from_urdf_file_opts(urdf_dir(), &o, &robot), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("is not a regular file");
    CHECK_STATUS(mr_robot_from_urdf_file("/dev/zero", NULL, NULL, &robot),
                 MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("RobotFromURDF: /dev/zero is not a regular file");
    CHECK(robot == sentinel);
}

/* Documents that are not XML 1.0 with namespaces: invalid_argument, "not XML (line N): ". */
static void test_not_xml(void) {
    static const char *const BAD[] = {
        "<robot name=\"r\"><link name=\"a\">&x;</link></robot>",
        "<robot name=\"r\"><link name=\"a<\"/></robot>",
        "<robot name=\"r\"><link name=\"a&\"/></robot>",
        "<robot name=\"r\"><link name=\"a\"/></robot><robot/>",
        "<robot name=\"r\"><link name=\"a\">&#1;</link></robot>",
        "<robot name=\"r\"><link name=\"a\">\x01</link></robot>",
        "<!doctype robot><robot name=\"r\"><link name=\"a\"/></robot>",
        "<!DOCTYPE robot><robot name=\"r\"><link name=\"a\"/></robot>",
        "<robot name=\"r\"><x:link name=\"a\"/></robot>",
        "<robot name=\"r\"><link name=\"\xc3\x28\"/></robot>",
    };
    size_t k;
    for (k = 0; k < sizeof BAD / sizeof BAD[0]; ++k) {
        mr_robot *robot = NULL;
        CHECK_STATUS(mr_robot_from_urdf(BAD[k], NULL, NULL, &robot), MR_STATUS_INVALID_ARGUMENT);
        CHECK(robot == NULL);
        if (k + 1 < sizeof BAD / sizeof BAD[0])
            CHECK_MESSAGE_HAS("RobotFromURDF: not XML (line 1): ");
        else
            CHECK_MESSAGE_HAS("not valid UTF-8");
    }
}

/* One revolute joint about z with a side branch "js" (revolute about x, limits [-1, 1]) and
 * a fixed side link "cam"; the tip "tip" is fixed 1 m along x. */
static const char BRANCH[] =
    "<robot name=\"branch\">\n"
    "  <link name=\"base\"/>\n"
    "  <link name=\"arm\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>\n"
    "  <link name=\"side\"><inertial><origin xyz=\"0 0.5 0\"/><mass value=\"2\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n"
    "  <link name=\"cam\"/>\n"
    "  <joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/><axis xyz=\"0 0 1\"/><limit lower=\"-2\" upper=\"2\" effort=\"5\" velocity=\"1\"/></joint>\n"
    "  <joint name=\"js\" type=\"revolute\"><parent link=\"arm\"/><child link=\"side\"/><origin xyz=\"0 0 1\"/><axis xyz=\"1 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"5\" velocity=\"1\"/></joint>\n"
    "  <joint name=\"jc\" type=\"fixed\"><parent link=\"arm\"/><child link=\"cam\"/></joint>\n"
    "  <link name=\"tip\"/>\n"
    "  <joint name=\"jt\" type=\"fixed\"><parent link=\"arm\"/><child link=\"tip\"/><origin xyz=\"1 0 0\"/></joint>\n"
    "</robot>";

/* The layout of mr_urdf_options before the lock fields (a caller built against it). */
typedef struct {
    size_t struct_size;
    const char *base;
    const char *tip;
    int inertia;
} urdf_options_v1;

/* Side branches locked at given values: their inertia moves; every bad lock is refused
 * naming the joint, nothing written. */
static void test_lock(void) {
    mr_urdf_options o;
    urdf_options_v1 v1;
    mr_robot *robot = NULL;
    mr_robot *const sentinel = (mr_robot *)&o;
    const char *names[2] = {"js", "jc"};
    double values[2] = {1.0, 0.0};
    double mlist[32];
    CHECK_OK(mr_urdf_options_default(&o));
    CHECK(o.lock_len == 0 && o.lock_names == NULL && o.lock_values == NULL);
    o.tip = "tip";
    o.lock_len = 2;
    o.lock_names = names;
    o.lock_values = values;
    CHECK_OK(mr_robot_from_urdf_opts(BRANCH, &o, &robot));
    if (robot != NULL) {
        /* The body's centre of mass: (0, cos(1)/3, (2 + sin 1)/3). */
        CHECK_OK(mr_robot_mlist(robot, mlist, 32));
        CHECK(fabs(mlist[13] - cos(1.0) / 3.0) < 1e-12 && fabs(mlist[14] - (2.0 + sin(1.0)) / 3.0) < 1e-12);
        mr_robot_free(robot);
    }
    robot = sentinel;
    values[0] = 1.5;
    CHECK_STATUS(mr_robot_from_urdf_opts(BRANCH, &o, &robot), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("RobotFromURDF: <joint name=\"js\"> (line 7): the locked value 1.5 is outside its limits [-1, 1]");
    values[0] = 0.0;
    values[1] = 0.5;
    CHECK_STATUS(mr_robot_from_urdf_opts(BRANCH, &o, &robot), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("only revolute, continuous and prismatic joints can be locked");
    names[1] = "j1";
    CHECK_STATUS(mr_robot_from_urdf_opts(BRANCH, &o, &robot), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("joint \"j1\" is on the chain and cannot be locked");
    names[1] = "nope";
    CHECK_STATUS(mr_robot_from_urdf_opts(BRANCH, &o, &robot), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("RobotFromURDF: locked joint \"nope\" not found");
    o.lock_names = NULL;
    CHECK_STATUS(mr_robot_from_urdf_opts(BRANCH, &o, &robot), MR_STATUS_NULL_POINTER);
    o.lock_names = names;
    o.lock_values = NULL;
    CHECK_STATUS(mr_robot_from_urdf_opts(BRANCH, &o, &robot), MR_STATUS_NULL_POINTER);
    CHECK(robot == sentinel);
    /* A caller of the older, smaller struct: accepted, nothing locked. */
    v1.struct_size = sizeof v1;
    v1.base = NULL;
    v1.tip = "tip";
    v1.inertia = MR_INERTIA_STRICT;
    CHECK(sizeof v1 < sizeof o);
    robot = NULL;
    CHECK_OK(mr_robot_from_urdf_opts(BRANCH, (const mr_urdf_options *)(const void *)&v1, &robot));
    if (robot != NULL) {
        CHECK_OK(mr_robot_mlist(robot, mlist, 32));
        CHECK(fabs(mlist[13] - 1.0 / 3.0) < 1e-12 && fabs(mlist[14] - 2.0 / 3.0) < 1e-12);
        mr_robot_free(robot);
    }
}

/* The robot JSON: the two-step getter, the round trip, the checks of mr_robot_from_json. */
static void test_json(void) {
    mr_robot *robot = NULL, *back = NULL;
    mr_robot *const sentinel = (mr_robot *)&robot;
    size_t len = 0, len2 = 0;
    char small[8] = "xxxxxxx";
    char *json = NULL, *json2 = NULL;
    CHECK_OK(mr_robot_from_urdf(BRANCH, NULL, "tip", &robot));
    if (robot == NULL) return;
    CHECK_OK(mr_robot_to_json(robot, NULL, 0, &len));
    CHECK(len > 100);
    CHECK_STATUS(mr_robot_to_json(robot, small, sizeof small, &len2), MR_STATUS_BUFFER_TOO_SMALL);
    CHECK(strcmp(small, "xxxxxxx") == 0 && len2 == 0);
    CHECK_STATUS(mr_robot_to_json(NULL, NULL, 0, &len2), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_robot_to_json(robot, NULL, 0, NULL), MR_STATUS_NULL_POINTER);
    json = (char *)malloc(len + 1);
    CHECK_OK(mr_robot_to_json(robot, json, len + 1, &len2));
    CHECK(len2 == len && strlen(json) == len);
    CHECK(strncmp(json, "{\n  \"name\": \"branch\",\n  \"base\": \"base\",\n  \"tip\": \"tip\",\n  \"n\": 1,", 60) == 0);
    CHECK_OK(mr_robot_from_json(json, &back));
    if (back != NULL) {
        CHECK_OK(mr_robot_to_json(back, NULL, 0, &len2));
        json2 = (char *)malloc(len2 + 1);
        CHECK_OK(mr_robot_to_json(back, json2, len2 + 1, &len2));
        CHECK(strcmp(json, json2) == 0);
        free(json2);
        mr_robot_free(back);
    }
    back = sentinel;
    CHECK_STATUS(mr_robot_from_json("{\"n\": 1}", &back), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("RobotFromJSON: key \"name\" missing");
    CHECK_STATUS(mr_robot_from_json("{", &back), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("RobotFromJSON: not JSON: ");
    CHECK_STATUS(mr_robot_from_json("\xff", &back), MR_STATUS_INVALID_ARGUMENT);
    CHECK_MESSAGE_HAS("not valid UTF-8");
    CHECK_STATUS(mr_robot_from_json(NULL, &back), MR_STATUS_NULL_POINTER);
    CHECK_STATUS(mr_robot_from_json(json, NULL), MR_STATUS_NULL_POINTER);
    CHECK(back == sentinel);
    free(json);
    mr_robot_free(robot);
}

int main(void) {
    test_options();
    test_lock();
    test_json();
    test_not_xml();
    test_malformed();
    test_one_dof_by_hand();
    test_getter_statuses();
    test_real_robots();
    return finish("test_robot");
}
