// A cbuffer with scalars and vectors; the pixel shader returns a tinted colour. Each float3
// is followed by a float, so HLSL's packing and Vulkan's std140-style layout agree (see
// `hlsl_cbuffer_packing_naga_cannot_represent_is_an_error` for the other order).
cbuffer Params : register(b0)
{
    float4 tint;
    float3 offset;
    float  intensity;
};

float4 PSMain() : SV_Target
{
    return float4(tint.rgb * intensity + offset, tint.a);
}
