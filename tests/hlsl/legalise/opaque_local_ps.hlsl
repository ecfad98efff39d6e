// A local variable of texture type, assigned on one branch of an `if`: copy propagation of
// the opaque value (legalisation) turns the loads into the global's.
Texture2D    day   : register(t0);
Texture2D    night : register(t1);
SamplerState smp   : register(s0);

cbuffer Params : register(b0)
{
    float blend;
};

float4 PSMain(float4 pos : SV_Position, float2 uv : TEXCOORD0) : SV_Target
{
    Texture2D chosen = day;
    float4 base = chosen.Sample(smp, uv);
    return lerp(base, night.Sample(smp, uv), blend);
}
