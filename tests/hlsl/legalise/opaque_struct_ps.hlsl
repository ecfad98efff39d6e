// A struct with texture and sampler members, filled from globals: legal HLSL, opaque values
// in a struct are not legal SPIR-V for Vulkan until scalar replacement splits the struct.
Texture2D    albedo : register(t0);
SamplerState smp    : register(s0);

struct Surface
{
    Texture2D    tex;
    SamplerState sampler_;
    float        scale;
};

float4 shade(Surface s, float2 uv)
{
    return s.tex.Sample(s.sampler_, uv) * s.scale;
}

float4 PSMain(float4 pos : SV_Position, float2 uv : TEXCOORD0) : SV_Target
{
    Surface s;
    s.tex = albedo;
    s.sampler_ = smp;
    s.scale = 0.5;
    return shade(s, uv);
}
