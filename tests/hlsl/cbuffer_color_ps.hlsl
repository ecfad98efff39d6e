// A cbuffer with scalars and vectors; the pixel shader returns a tinted colour.
cbuffer Params : register(b0)
{
    float4 tint;
    float  intensity;
    float3 offset;
};

float4 PSMain() : SV_Target
{
    return float4(tint.rgb * intensity + offset, tint.a);
}
