// Texture2D + SamplerState, sampled at an interpolated coordinate.
Texture2D    albedo        : register(t0);
SamplerState linearSampler : register(s0);

struct PSInput
{
    float4 position : SV_Position;
    float2 uv       : TEXCOORD0;
};

float4 PSMain(PSInput input) : SV_Target
{
    float4 texel = albedo.Sample(linearSampler, input.uv);
    return float4(texel.rgb * 0.5 + 0.5, texel.a);
}
