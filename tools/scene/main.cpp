// obscura-scene: writes the classic techniques into any glTF file.
//   obscura-scene apply IN.gltf|IN.glb -o OUT --preset NAME [--material NAME|INDEX]... [--mesh NAME|INDEX]... [--SETTING VALUE]...
//   obscura-scene presets     lists the presets and their settings
// docs/command-line.md has the settings; docs/tutorial.md walks through each preset.
// Exit codes: 0 success, 1 bad input or arguments (every problem listed), 5 the output could not
// be written.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "presets.h"
#include "render/render_plan.h"
#include "scene/gltf_loader.h"
#include "util/error.h"
#include "util/version.h"

namespace {

using namespace obscura;

struct SettingHelp {
    const char* name;
    const char* help;
};

// Every preset's settings (presets.cpp's table says which preset takes which).
const SettingHelp kSettings[] = {
    {"environment", "chrome: sky (the analytic sky) or an equirectangular PNG/JPEG (default: the scene's source, else sky)"},
    {"map-size", "the generated map's size in texels (default 256)"},
    {"combine", "MODULATE, REPLACE, DECAL or ADD (defaults: chrome REPLACE, phong-map ADD, else MODULATE)"},
    {"plane", "contours: A,B,C,D, the world plane the lines are parallel to (default 0,1,0,0)"},
    {"spacing", "contours: world units between lines (default a tenth of the model's extent along the normal)"},
    {"line-width", "contours: the dark part of each spacing, 0..1 (default 0.2)"},
    {"ambient", "texture shading: R,G,B (defaults: 0.1,0.1,0.1; skin 0.05,0.03,0.03)"},
    {"diffuse", "texture shading: R,G,B (defaults: 0.7,0.7,0.7; skin 0.9,0.6,0.5)"},
    {"specular", "texture-shading and phong-map: R,G,B (defaults 0.5,0.5,0.5 and 1,1,1)"},
    {"shininess", "texture-shading and phong-map: the Phong exponent (defaults 32 and 60)"},
    {"lut-size", "texture shading: the table's size (default 256)"},
    {"evaluate", "texture shading: vertex or fragment (default fragment)"},
    {"height", "bump: the height image, PNG or JPEG (default: round bumps)"},
    {"scale", "bump: height units per texel value (default 2% of the model's radius)"},
    {"image", "projective: the projected image, PNG or JPEG (default: a checker)"},
    {"projector-position", "projective: X,Y,Z in the world (default: above and in front of the model)"},
    {"projector-target", "projective: X,Y,Z the projector looks at (default: the model's centre)"},
    {"projector-up", "projective: X,Y,Z (default 0,1,0)"},
    {"projector-fov", "projective: vertical field of view in degrees (default: the model's size from the projector)"},
};

void listPresets() {
    for (const auto& p : presets::presetTable()) {
        std::printf("%-16s %s\n", p.name.c_str(), p.summary.c_str());
        std::string options;
        for (const auto& o : p.options) options += " --" + o;
        std::printf("%-16s settings:%s\n", "", options.c_str());
    }
}

std::string lowerExtension(const std::filesystem::path& p) {
    std::string e = p.extension().string();
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

int apply(const std::string& input, const std::string& output, const std::string& presetName,
          const presets::PresetTargets& targets, const std::map<std::string, std::string>& settings,
          const std::vector<std::string>& unknownArguments) {
    const presets::PresetInfo& info = presets::presetNamed(presetName);
    const std::string inExtension = lowerExtension(input), outExtension = lowerExtension(output);
    if (outExtension != ".gltf" && outExtension != ".glb")
        throw InputError("-o " + output + ": expected a .gltf or .glb file name");
    const scene::Scene scene = scene::loadScene(input);
    presets::GltfDocument document = presets::readGltfDocument(input);
    if ((outExtension == ".glb") != document.glb)
        throw InputError("-o " + output + ": " + input + " is a " + (document.glb ? "GLB" : ".gltf (JSON)") +
                         " file; write the same kind (" + (document.glb ? ".glb" : ".gltf") + ")");
    presets::PresetRequest request;
    request.kind = info.kind;
    request.targets = targets;
    request.settings = settings;
    request.unknownArguments = unknownArguments;
    const presets::PresetResult result = presets::applyPreset(document, scene, request);
    const std::vector<int>& written = result.materials;
    const std::filesystem::path out(output);
    const std::vector<std::string> embedded =
        presets::relocateGltfDocument(document, out.parent_path().empty() ? std::filesystem::path(".") : out.parent_path());
    for (const auto& file : embedded)
        std::printf("obscura-scene: %s is outside %s's folder: embedded as a data URI\n", file.c_str(), output.c_str());
    // The result must load as the renderer reads it (the OBSCURA_* schemas included) and make a
    // render plan before it is written.
    const std::vector<uint8_t> bytes = presets::serializeGltfDocument(document);
    try {
        (void)buildRenderPlan(scene::loadSceneFromMemory(bytes, out.filename().string(), document.folder), PlanOptions{});
    } catch (const InputError& e) {
        throw std::runtime_error(std::string("the preset wrote a file that does not load (a bug in obscura-scene): ") + e.what());
    }
    presets::writeGltfDocument(document, out);
    for (const auto& note : result.notes) std::printf("obscura-scene: %s\n", note.c_str());
    std::string materials;
    for (const int m : written) {
        const auto& material = document.json["materials"][size_t(m)];
        materials += (materials.empty() ? "" : ", ") + std::to_string(m) +
                     (material.contains("name") ? " '" + material["name"].get<std::string>() + "'" : std::string());
    }
    std::printf("obscura-scene: wrote %s: %s on material%s %s\n", output.c_str(), info.name.c_str(),
                written.size() == 1 ? "" : "s", materials.c_str());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"obscura-scene: write the classic techniques (OBSCURA_* extensions) into any glTF 2.0 file"};
    app.set_version_flag(
        "--version", [] { return versionText("obscura-scene", ""); }, "print the version and exit");
    app.require_subcommand(1);
    CLI::App* applyCommand = app.add_subcommand("apply", "apply a preset to the materials or meshes named (all by default)");
    applyCommand->allow_extras(); // unknown words are listed with the other problems
    CLI::App* listCommand = app.add_subcommand("presets", "list the presets and their settings");
    std::string input, output, preset;
    presets::PresetTargets targets;
    applyCommand->add_option("input", input, "the glTF file (.gltf or .glb)")->required();
    applyCommand->add_option("-o,--output", output, "the file to write (.gltf for a .gltf, .glb for a .glb)")->required();
    std::string presetNames;
    for (const auto& p : presets::presetTable()) presetNames += (presetNames.empty() ? "" : ", ") + p.name;
    applyCommand->add_option("--preset", preset, "the technique: " + presetNames)->required();
    applyCommand->add_option("--material", targets.materials, "a material's name or index (repeatable)");
    applyCommand->add_option("--mesh", targets.meshes,
                             "a mesh's name or index (repeatable): its primitives' materials, copied where shared");
    std::map<std::string, std::string> values;
    std::vector<std::pair<std::string, CLI::Option*>> settingOptions;
    for (const auto& s : kSettings)
        settingOptions.emplace_back(s.name, applyCommand->add_option("--" + std::string(s.name), values[s.name], s.help));
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return 1; // bad arguments are bad input (exit 1), as a bad setting is
    }
    try {
        if (listCommand->parsed()) {
            listPresets();
            return 0;
        }
        std::map<std::string, std::string> settings;
        for (const auto& [name, option] : settingOptions)
            if (option->count() > 0) settings[name] = values[name];
        return apply(input, output, preset, targets, settings, applyCommand->remaining());
    } catch (const InputError& e) {
        std::fprintf(stderr, "obscura-scene: error: %s\n", e.what());
        return 1;
    } catch (const IoError& e) {
        std::fprintf(stderr, "obscura-scene: error: %s\n", e.what());
        return 5;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "obscura-scene: error: %s\n", e.what());
        return 4;
    }
}
