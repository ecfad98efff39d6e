// saturate, lerp, smoothstep, step and clamp on interpolated values.
struct PSInput
{
    float4 position : SV_Position;
    float3 color    : COLOR0;
    float  t        : TEXCOORD0;
};

float4 PSMain(PSInput input) : SV_Target
{
    float t = saturate(input.t);
    float3 a = lerp(input.color, float3(1.0, 1.0, 1.0), t);
    float edge = smoothstep(0.2, 0.8, t) * step(0.1, t);
    return float4(clamp(a * edge, 0.0, 1.0), 1.0);
}
