// Parameter set: typed keys, ranges, origins, and messages that name the key and where it came from.
#define BOOST_TEST_MODULE param_set
#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <fstream>
#include <unistd.h>

#include "modules/feature_extractor/orb_config.hpp"
#include "tlm/config/param_table.hpp"

using namespace orbvp;

namespace {

ParamSet model() {
    ParamSet p;
    OrbConfig::declare(p);
    return p;
}

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const ParamError& e) {
        return e.what();
    }
    return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

BOOST_AUTO_TEST_CASE(defaults_and_fixed_names) {
    const ParamSet p = model();
    BOOST_TEST(p.get_int("pyramid.levels") == 2);
    BOOST_TEST(p.get_real("pyramid.scale") == 1.2);
    BOOST_TEST(p.get_int("fast.threshold") == 20);
    BOOST_TEST(p.get_int("orientation.word_length") == 8);
    BOOST_TEST(p.get_int("features.max_per_level") == 4096);
    BOOST_TEST(p.get_text("descriptor.rotation") == "steer");
    BOOST_TEST(p.get_text("gaussian.kernel") == "exact256");
    BOOST_TEST(p.spec("fast.threshold").origin == "default");
    for (const auto& s : p.specs()) BOOST_TEST(!s.doc.empty(), s.key);
}

BOOST_AUTO_TEST_CASE(set_records_origin) {
    ParamSet p = model();
    p.set_assignment("fast.threshold=0x1e", "--set fast.threshold=0x1e");
    BOOST_TEST(p.get_int("fast.threshold") == 30);
    BOOST_TEST(p.spec("fast.threshold").origin == "--set fast.threshold=0x1e");
    p.set("pyramid.scale", "1.5", "scenario.yaml:4");
    BOOST_TEST(p.get_real("pyramid.scale") == 1.5);
    BOOST_TEST(p.spec("pyramid.scale").origin == "scenario.yaml:4");
    const auto j = p.to_json();
    BOOST_TEST(j["fast.threshold"].get<long long>() == 30);
    BOOST_TEST(j["pyramid.scale"].get<double>() == 1.5);
    BOOST_TEST(j["descriptor.rotation"].get<std::string>() == "steer");
}

BOOST_AUTO_TEST_CASE(unknown_key) {
    ParamSet p = model();
    const std::string m = error_of([&] { p.set_assignment("fast.treshold=20", "--set fast.treshold=20"); });
    BOOST_TEST(contains(m, "--set fast.treshold=20: unknown parameter 'fast.treshold'"), m);
    BOOST_TEST(contains(m, "fast.threshold"), "lists the known keys: " << m);
    const std::string g = error_of([&] { p.get_int("no.such"); });
    BOOST_TEST(contains(g, "unknown parameter 'no.such'"), g);
}

BOOST_AUTO_TEST_CASE(bad_values) {
    ParamSet p = model();
    std::string m = error_of([&] { p.set("fast.threshold", "abc", "scenario.yaml:7"); });
    BOOST_TEST(m == "scenario.yaml:7: parameter 'fast.threshold' = 'abc': expected an integer in [0, 255]");
    m = error_of([&] { p.set("fast.threshold", "20.5", "--set"); });
    BOOST_TEST(contains(m, "parameter 'fast.threshold' = '20.5'"), m);
    m = error_of([&] { p.set("pyramid.scale", "fast", "--set"); });
    BOOST_TEST(contains(m, "parameter 'pyramid.scale' = 'fast': expected a number in [1.01, 4]"), m);
    m = error_of([&] { p.set("pyramid.scale", "nan", "--set"); });
    BOOST_TEST(contains(m, "pyramid.scale"), m);
    m = error_of([&] { p.set("descriptor.rotation", "clockwise", "--set"); });
    BOOST_TEST(contains(m, "parameter 'descriptor.rotation' = 'clockwise': expected one of steer, paper"), m);
    m = error_of([&] { p.set_assignment("fast.threshold", "--set"); });
    BOOST_TEST(contains(m, "'fast.threshold': expected key=value"), m);
    m = error_of([&] { p.set_assignment("=3", "--set"); });
    BOOST_TEST(contains(m, "expected key=value"), m);
    BOOST_TEST(p.get_int("fast.threshold") == 20);  // a refused value changes nothing
    BOOST_TEST(p.spec("fast.threshold").origin == "default");
}

BOOST_AUTO_TEST_CASE(out_of_range) {
    ParamSet p = model();
    std::string m = error_of([&] { p.set("fast.threshold", "300", "--set fast.threshold=300"); });
    BOOST_TEST(m == "--set fast.threshold=300: parameter 'fast.threshold' = '300': expected an integer in [0, 255]");
    m = error_of([&] { p.set("orientation.word_length", "3", "--set"); });
    BOOST_TEST(contains(m, "'orientation.word_length' = '3': expected an integer in [4, 21]"), m);
    m = error_of([&] { p.set("pyramid.scale", "1.0", "--set"); });
    BOOST_TEST(contains(m, "'pyramid.scale' = '1.0'"), m);
    m = error_of([&] { p.set("pyramid.levels", "99999999999999999999", "--set"); });
    BOOST_TEST(contains(m, "pyramid.levels"), m);
    BOOST_CHECK_NO_THROW(p.set("fast.threshold", "255", "--set"));
    // Decimal unless 0x says otherwise: a leading zero is no octal.
    p.set("fast.threshold", "020", "--set");
    BOOST_TEST(p.get_int("fast.threshold") == 20);
    p.set("fast.threshold", "+08", "--set");
    BOOST_TEST(p.get_int("fast.threshold") == 8);
    for (const char* bad : {"0o17", "0b11", " 20", "20 ", "--5", "0x", "1e3"}) {
        m = error_of([&] { p.set("fast.threshold", bad, "--set"); });
        BOOST_TEST(contains(m, "expected an integer in [0, 255]"), bad << ": " << m);
    }
    BOOST_CHECK_NO_THROW(p.set("fast.threshold", "0", "--set"));
}

namespace {

enum class Mode { Fast, Exact };

// A struct declared the way every configuration is: one line a parameter.
struct Knobs {
    int count;
    double rate;
    Mode mode;
    bool check;
    std::string name;
    Knobs() { params().set_defaults(*this); }
    static const ParamTable<Knobs>& params() {
        static const auto table =
            ParamTable<Knobs>()
                .integer("k.count", &Knobs::count, 3, 0, 8, "items", "how many")
                .real("k.rate", &Knobs::rate, 0.5, 0, 1, "", "how often")
                .choice("k.mode", &Knobs::mode, {{"fast", Mode::Fast}, {"exact", Mode::Exact}}, "which way")
                .choice("k.check", &Knobs::check, {{"off", false}, {"on", true}}, "whether")
                .file("k.name", &Knobs::name, "", "which file");
        return table;
    }
};

}  // namespace

BOOST_AUTO_TEST_CASE(a_table_line_gives_the_default_the_declaration_and_the_value) {
    const Knobs defaults;
    BOOST_TEST(defaults.count == 3);
    BOOST_TEST(defaults.rate == 0.5);
    BOOST_TEST((defaults.mode == Mode::Fast));
    BOOST_TEST(!defaults.check);
    ParamSet p;
    Knobs::params().declare(p);
    BOOST_TEST(p.get_int("k.count") == 3);
    BOOST_TEST(p.spec("k.count").unit == "items");
    BOOST_TEST(p.spec("k.mode").choices == (std::vector<std::string>{"fast", "exact"}));
    BOOST_TEST(p.spec("k.name").names_file);
    BOOST_TEST(!p.spec("k.count").names_file);
    p.set("k.count", "7", "--set");
    p.set("k.rate", "0.25", "--set");
    p.set("k.mode", "exact", "--set");
    p.set("k.check", "on", "--set");
    p.set("k.name", "x.yaml", "--set");
    Knobs k;
    Knobs::params().read(p, k);
    BOOST_TEST(k.count == 7);
    BOOST_TEST(k.rate == 0.25);
    BOOST_TEST((k.mode == Mode::Exact));
    BOOST_TEST(k.check);
    BOOST_TEST(k.name == "x.yaml");
    BOOST_TEST(key_of(&Knobs::rate) == "k.rate");
    BOOST_TEST(key_of(&Knobs::check) == "k.check");
    BOOST_TEST(contains(p.to_markdown(), "| `k.count` | `7` | 0 .. 8 |  | items | how many |"));
    BOOST_TEST(contains(p.to_markdown(), "| `k.mode` | `exact` | fast \\| exact |  |  | which way |"));
}

BOOST_AUTO_TEST_CASE(declaration_errors_are_logic_errors) {
    ParamSet p;
    Knobs::params().declare(p);
    BOOST_CHECK_THROW(Knobs::params().declare(p), std::logic_error);
    BOOST_CHECK_THROW(p.get_int("k.rate"), std::logic_error);
    BOOST_TEST(p.get_real("k.count") == 3.0);
    BOOST_TEST(p.has("k.count"));
    BOOST_TEST(!p.has("k.c"));
}

BOOST_AUTO_TEST_CASE(config_cross_checks_name_the_key) {
    ParamSet p = model();
    p.set("descriptor.pattern", "/nonexistent/pattern.txt", "--set");
    std::string m = error_of([&] { OrbConfig::from(p); });
    BOOST_TEST(contains(m, "descriptor.pattern: /nonexistent/pattern.txt: no such BRIEF pattern file"), m);
    // A pattern reaching (15, 15), radius 21.2: rotated, it needs a border of 22.
    const std::string path = "/tmp/orbvp_param_test_pattern_" + std::to_string(::getpid()) + ".txt";
    {
        std::ofstream out(path);
        out << "15 15 -1 0\n";
        for (int i = 1; i < 256; ++i) out << "1 2 -3 4\n";
    }
    ParamSet q = model();
    q.set("descriptor.pattern", path, "--set");
    q.set("features.border", "21", "--set");
    m = error_of([&] { OrbConfig::from(q); });
    BOOST_TEST(contains(m, "features.border = 21"), m);
    BOOST_TEST(contains(m, "expected at least 22"), m);
    q.set("features.border", "22", "--set");
    BOOST_CHECK_NO_THROW(OrbConfig::from(q));
    std::remove(path.c_str());
    const OrbConfig c = OrbConfig::from(model());
    BOOST_TEST(c.pyramid_levels == 2);
    BOOST_TEST(c.pattern.size() == 256u);
    BOOST_TEST((c.descriptor_rotation == RotationSense::Steer));
    BOOST_TEST((c.descriptor_polarity == BitPolarity::Paper));
    BOOST_TEST((c.gaussian_kernel == GaussianCoefficients::Exact256));
}
