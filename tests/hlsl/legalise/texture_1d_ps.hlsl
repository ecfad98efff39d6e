// 1D textures: a sampled 1D texture, a 1D depth comparison, a 1D-array storage texture.
// WGSL has texture_1d but no 1D depth texture and no 1D-array storage texture.
Texture1D                 ramp    : register(t0);
Texture1D                 shadow  : register(t1);
RWTexture1DArray<float4>  history : register(u0);
SamplerState              smp     : register(s0);
SamplerComparisonState    cmp     : register(s1);

float4 PSMain(float4 pos : SV_Position, float u : TEXCOORD0) : SV_Target
{
    float lit = shadow.SampleCmpLevelZero(cmp, u, 0.5);
    float4 c = ramp.Sample(smp, u) * lit;
    history[uint2(0, 0)] = c;
    return c;
}
