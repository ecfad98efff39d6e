// Textures and samplers passed to functions. HLSL allows opaque types as parameters; SPIR-V
// for Vulkan does not, until inlining (glslang's legalisation) removes the calls.
Texture2D    albedo : register(t0);
Texture2D    detail : register(t1);
SamplerState smp    : register(s0);

float4 fetch(Texture2D t, SamplerState s, float2 uv)
{
    return t.Sample(s, uv);
}

float4 PSMain(float4 pos : SV_Position, float2 uv : TEXCOORD0) : SV_Target
{
    return fetch(albedo, smp, uv) * fetch(detail, smp, uv * 4.0);
}
