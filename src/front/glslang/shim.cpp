// What glslang 12.0.0's C interface lacks:
// - the two entry-point setters (glslang 13 added `glslang_shader_set_entry_point` and
//   `glslang_shader_set_source_entry_point`). Without them glslang compiles HLSL to an empty
//   `main`, silently: the HLSL front end needs to be told which function is the entry point.
// - SPIR-V generation with the optimiser on. `glslang_program_SPIRV_generate` uses default
//   `SpvOptions` (`disableOptimizer = true`), which skips the legalisation glslangValidator
//   runs on HLSL (inlining, scalar replacement, dead-code removal: SPIRV-Tools-opt, which
//   Debian's libSPIRV links); 12.0.0's `_with_options` takes a struct of another layout than
//   glslang-sys declares. `halfway_glslang_program_spirv` calls `GlslangToSpv` as
//   glslangValidator does.
//
// Compiled by halfway's build.rs, only when the linked glslang is Debian's 12.0.0 (the
// `flavor` metadata in .cargo/config.toml), against Debian's /usr/include/glslang headers.
//
// Layout assumption, the one thing this file relies on beyond the public C++ API:
// glslang's C interface (glslang/CInterface/glslang_c_interface.cpp) defines
//     typedef struct glslang_shader_s { glslang::TShader* shader; std::string preprocessedGLSL; ... }
// i.e. the TShader* is the FIRST member, so a `glslang_shader_t*` points at a `TShader*`;
// likewise `typedef struct glslang_program_s { glslang::TProgram* program; ... }`.
// That definition is private to the .cpp, so it is checked against the binary instead:
// Debian's libglslang.a disassembles `glslang_shader_set_preamble` as
//     mov (%rdi),%rax ; mov %rsi,0x50(%rax) ; ret
// (load the first member, store into TShader::preamble), and the 16.x sources glslang-sys
// vendors define the struct the same way.

#include <string>
#include <vector>

#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/SPIRV/Logger.h>

namespace {
// The public prefix of glslang's private `glslang_shader_s`.
struct ShaderPrefix {
    glslang::TShader* shader;
};

// The public prefix of glslang's private `glslang_program_s`.
struct ProgramPrefix {
    glslang::TProgram* program;
};

// What `halfway_glslang_program_spirv` returns; freed by `halfway_glslang_spirv_delete`.
struct Spirv {
    std::vector<unsigned int> words;
    std::string messages;
};
} // namespace

extern "C" {

// The name the SPIR-V entry point gets (glslang's `-e`). TShader copies the string.
void halfway_glslang_shader_set_entry_point(void* shader, const char* name)
{
    static_cast<ShaderPrefix*>(shader)->shader->setEntryPoint(name);
}

// The HLSL function that is the entry point (glslang's `--source-entrypoint`). TShader copies
// the string into a std::string member.
void halfway_glslang_shader_set_source_entry_point(void* shader, const char* name)
{
    static_cast<ShaderPrefix*>(shader)->shader->setSourceEntryPoint(name);
}

// SPIR-V for `stage` (an `EShLanguage`, whose values `glslang_stage_t` repeats) of a linked
// program, with the options glslangValidator uses by default: the optimiser on (for HLSL
// input `GlslangToSpv` then runs the legalisation passes; for GLSL it changes nothing) and
// spirv-val in-process (as `glslang_program_SPIRV_generate` does). Null when the program has
// no intermediate for the stage or glslang throws (it allocates).
void* halfway_glslang_program_spirv(void* program, int stage)
{
    try {
        const glslang::TIntermediate* intermediate
            = static_cast<ProgramPrefix*>(program)->program->getIntermediate(
                static_cast<EShLanguage>(stage));
        if (intermediate == nullptr) {
            return nullptr;
        }
        glslang::SpvOptions options;
        options.disableOptimizer = false;
        // `OpLine`s, so that errors found in the module can name the source line.
        options.generateDebugInfo = true;
        options.validate = true;
        spv::SpvBuildLogger logger;
        Spirv* result = new Spirv;
        glslang::GlslangToSpv(*intermediate, result->words, &logger, &options);
        result->messages = logger.getAllMessages();
        return result;
    } catch (...) {
        return nullptr;
    }
}

size_t halfway_glslang_spirv_size(const void* spirv)
{
    return static_cast<const Spirv*>(spirv)->words.size();
}

const unsigned int* halfway_glslang_spirv_words(const void* spirv)
{
    return static_cast<const Spirv*>(spirv)->words.data();
}

// NUL-terminated; valid until `halfway_glslang_spirv_delete`.
const char* halfway_glslang_spirv_messages(const void* spirv)
{
    return static_cast<const Spirv*>(spirv)->messages.c_str();
}

void halfway_glslang_spirv_delete(void* spirv)
{
    delete static_cast<Spirv*>(spirv);
}

} // extern "C"
