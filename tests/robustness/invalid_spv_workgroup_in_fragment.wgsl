// Found by the SPIR-V fuzzer (seed 6): a fragment entry point that reaches a workgroup
// variable, here through a call. WGSL (and Vulkan, GLSL, HLSL) allow workgroup memory only in
// compute shaders; naga's validator let it through, and the SPIR-V failed spirv-val.
var<workgroup> shared_sum: f32;

fn accumulate(x: f32) -> f32 {
    shared_sum = shared_sum + x;
    return shared_sum;
}

@fragment
fn main(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(accumulate(p.x), 0.0, 0.0, 1.0);
}
