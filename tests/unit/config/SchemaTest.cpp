#include <gtest/gtest.h>
#include <stdexcept>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>

namespace {

te::Schema inputSchema() {
    te::Schema s;
    s.group("input", "Where frames come from");
    s.add("input.mode", "synthetic", "Frame source")
        .oneOf({"camera", "video", "image", "synthetic"});
    s.add("input.cameraindex", 0, "Camera device index").atLeast(0);
    s.add("input.size.width", 1920, "Requested frame width").range(16, 16384).unit("px");
    s.add("input.fps", 30.0, "Frame rate limit").range(0.5, 240).unit("Hz");
    s.add("input.imagelist", te::Value::List{"a.jpg"}, "Images to cycle through");
    s.addList("input.weights", te::ValueType::Float, {}, "Per-image weights").range(0, 1);
    s.add("input.loop", true, "Restart at the end");
    s.add("tile", 64, "Tile size")
        .validate(
            [](const te::Value& v) -> std::optional<std::string> {
                const auto n = v.asInt();
                if (n > 0 && (n & (n - 1)) == 0)
                    return std::nullopt;
                return "must be a power of two";
            },
            "a power of two");
    s.allowAnyUnder("demo");
    return s;
}

std::string firstLine(const std::string& s) {
    return s.substr(0, s.find('\n'));
}

std::string validationError(const std::string& text) {
    const auto pl = te::ParameterList::fromString(text, "app.plf");
    try {
        inputSchema().validate(pl);
    } catch (const te::Error& e) {
        return e.what();
    }
    return "(valid)";
}

} // namespace

TEST(Schema, DeclarationsKeepTypeDefaultAndRules) {
    const te::Schema s = inputSchema();
    const te::ParamSpec* width = s.find("input.size.width");
    ASSERT_NE(width, nullptr);
    EXPECT_EQ(width->type, te::ValueType::Int);
    EXPECT_EQ(width->defaultValue, te::Value(1920));
    EXPECT_EQ(width->unitName, "px");
    EXPECT_EQ(*width->minValue, 16);
    EXPECT_EQ(*width->maxValue, 16384);
    EXPECT_EQ(s.find("input.fps")->type, te::ValueType::Float);
    EXPECT_EQ(s.find("input.mode")->type, te::ValueType::String);
    EXPECT_EQ(s.find("input.imagelist")->type, te::ValueType::List);
    EXPECT_EQ(s.find("input.imagelist")->elementType, te::ValueType::String);
    EXPECT_EQ(s.find("input.weights")->elementType, te::ValueType::Float);
    EXPECT_EQ(s.find("nothing"), nullptr);
}

TEST(Schema, ProgrammerErrorsAreLogicErrors) {
    te::Schema s;
    s.add("a.b", 1, "x");
    EXPECT_THROW(s.add("a.b", 2, "again"), std::logic_error);
    EXPECT_THROW(s.add("a", 2, "a is a group"), std::logic_error);
    EXPECT_THROW(s.add("a.b.c", 2, "a.b is a value"), std::logic_error);
    EXPECT_THROW(s.add("bad..path", 2, "x"), std::logic_error);
    EXPECT_THROW(s.add("empty", te::Value::List{}, "needs addList"), std::logic_error);
    s.add("r", 100, "default outside its range").range(0, 10);
    te::ParameterList pl;
    EXPECT_THROW(s.applyDefaults(pl), std::logic_error);
    EXPECT_THROW((void)s.markdown(), std::logic_error);
}

TEST(Schema, ApplyDefaultsFillsOnlyMissing) {
    auto pl = te::ParameterList::fromString("input = { mode = video; }");
    inputSchema().applyDefaults(pl);
    EXPECT_EQ(pl.get<std::string>("input.mode"), "video");
    EXPECT_EQ(pl.get<int>("input.size.width"), 1920);
    EXPECT_EQ(pl.get<std::vector<double>>("input.weights"), std::vector<double>{});
    EXPECT_EQ(pl.locationOf("input.size.width").file, "<default>");
}

TEST(Schema, ValidAcceptsIntForFloatScalarForListAndFreeForm) {
    EXPECT_EQ(validationError("input = { fps = 60; imagelist = one.jpg; weights = 1, 0.5; }\n"
                              "demo = { anything = goes; nested = { x = 1; } }\ntile = 128;\n"),
              "(valid)");
}

TEST(Schema, UnknownKeySuggestsNearMiss) {
    EXPECT_EQ(validationError("inptu = {\n    mode = video;\n}\n"),
              "app.plf:2:5: unknown parameter 'inptu.mode' (did you mean 'input.mode'?)\n"
              "    2 |     mode = video;\n"
              "      |     ^");
}

TEST(Schema, UnknownKeyWithoutNearMiss) {
    EXPECT_EQ(validationError("colour = red;\n"),
              "app.plf:1:1: unknown parameter 'colour' (`thirdeye config --defaults` lists every "
              "parameter)\n"
              "    1 | colour = red;\n"
              "      | ^");
}

TEST(Schema, UnknownEmptyGroup) {
    EXPECT_EQ(firstLine(validationError("inptu = {}\n")),
              "app.plf:1:1: unknown parameter 'inptu' (`thirdeye config --defaults` lists every "
              "parameter)");
    EXPECT_EQ(validationError("input = { size = {} }\n"), "(valid)");
}

TEST(Schema, WrongTypeNamesKeyExpectedFoundAndWhere) {
    EXPECT_EQ(validationError("input = { size = { width = wide; } }\n"),
              "app.plf:1:20: wrong type for 'input.size.width': expected int, found string wide\n"
              "    1 | input = { size = { width = wide; } }\n"
              "      |                    ^");
    EXPECT_EQ(firstLine(validationError("input.loop = 1;\n")),
              "app.plf:1:1: wrong type for 'input.loop': expected bool, found int 1");
    EXPECT_EQ(firstLine(validationError("input.mode = 2018;\n")),
              "app.plf:1:1: wrong type for 'input.mode': expected string, found int 2018 (write "
              "\"2018\" in quotes for a string)");
    EXPECT_EQ(firstLine(validationError("input.fps = 1, 2;\n")),
              "app.plf:1:1: wrong type for 'input.fps': expected float, found list 1, 2");
}

TEST(Schema, GroupUsedAsValueAndValueAsGroup) {
    EXPECT_EQ(firstLine(validationError("input = { size = 5; }\n")),
              "app.plf:1:11: 'input.size' is a group of parameters (such as 'input.size.width'), "
              "found int 5");
    EXPECT_EQ(firstLine(validationError("input = { mode = { x = 1; } }\n")),
              "app.plf:1:11: wrong type for 'input.mode': expected string, found a group");
}

TEST(Schema, OutOfRangeListsTheRange) {
    EXPECT_EQ(firstLine(validationError("input.size.width = 99999;\n")),
              "app.plf:1:1: value 99999 of 'input.size.width' is out of range: must be between 16 "
              "and 16384 px");
    EXPECT_EQ(firstLine(validationError("input.cameraindex = -1;\n")),
              "app.plf:1:1: value -1 of 'input.cameraindex' is out of range: must be at least 0");
    EXPECT_EQ(
        firstLine(validationError("input.weights = 0.5, 2;\n")),
        "app.plf:1:1: value 2 of element 2 of 'input.weights' is out of range: must be between "
        "0 and 1");
}

TEST(Schema, NotOneOfTheAllowedValues) {
    EXPECT_EQ(firstLine(validationError("input.mode = vidoe;\n")),
              "app.plf:1:1: value vidoe of 'input.mode' is not one of the allowed values: camera, "
              "video, image, synthetic (did you mean 'video'?)");
}

TEST(Schema, CustomCheck) {
    EXPECT_EQ(firstLine(validationError("tile = 100;\n")),
              "app.plf:1:1: invalid value 100 for 'tile': must be a power of two");
}

TEST(Schema, MergeCombinesSchemas) {
    te::Schema a = inputSchema();
    te::Schema b;
    b.group("render", "Drawing");
    b.add("render.msaa", 4, "Samples").oneOf({});
    a.merge(b);
    EXPECT_NE(a.find("render.msaa"), nullptr);
    EXPECT_EQ(a.groups().back().first, "render");
    EXPECT_THROW(a.merge(b), std::logic_error); // declared twice
}

TEST(Schema, DefaultsTextIsValidPlfWithDocs) {
    const te::Schema s = inputSchema();
    const std::string text = s.defaultsText();
    const auto parsed = te::ParameterList::fromString(text, "defaults");
    s.validate(parsed);
    te::ParameterList filled;
    s.applyDefaults(filled);
    EXPECT_EQ(parsed, filled);
    EXPECT_NE(text.find("# Where frames come from\ninput = {\n"), std::string::npos) << text;
    EXPECT_NE(text.find("    # Frame source (string; one of: camera, video, image, synthetic)\n"
                        "    mode = synthetic;\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("        # Requested frame width [px] (int; 16 to 16384)\n"
                        "        width = 1920;\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("# Tile size (int; a power of two)\ntile = 64;\n"), std::string::npos)
        << text;
    EXPECT_NE(text.find("weights = [];"), std::string::npos) << text;
}

TEST(Schema, MarkdownReference) {
    const std::string md = inputSchema().markdown();
    EXPECT_EQ(md.rfind("# Configuration reference\n", 0), 0u);
    EXPECT_NE(md.find("## `input`\n\nWhere frames come from\n\n| Parameter |"), std::string::npos)
        << md;
    EXPECT_NE(md.find("| `input.mode` | string | `synthetic` |  | one of: `camera`, `video`, "
                      "`image`, `synthetic` | Frame source |\n"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("## `input.size`\n\n| Parameter"), std::string::npos) << md;
    EXPECT_NE(md.find("| `input.size.width` | int | `1920` | px | 16 to 16384 | Requested frame "
                      "width |\n"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("| `input.weights` | list of float | `[]` |"), std::string::npos) << md;
    EXPECT_NE(md.find("## Top level\n"), std::string::npos) << md;
    EXPECT_NE(md.find("Any keys are accepted under `demo`."), std::string::npos) << md;
}

TEST(Schema, MarkdownEscapesTableCells) {
    te::Schema s;
    s.add("sep", "a|b", "Pipe | inside");
    const std::string md = s.markdown();
    EXPECT_NE(md.find("| `sep` | string | `a\\|b` |  |  | Pipe \\| inside |"), std::string::npos)
        << md;
}
