// Matrix forms: row vectors (mul(v, M)), float3x3 from a float4x4, transpose.
cbuffer Matrices : register(b0)
{
    float4x4 world;
    float4x4 viewProjection;
};

struct VSOutput
{
    float4 position : SV_Position;
    float3 normal   : NORMAL;
};

VSOutput VSMain(float3 position : POSITION, float3 normal : NORMAL)
{
    VSOutput output;
    float4 p = mul(float4(position, 1.0), transpose(world));
    output.position = mul(viewProjection, p);
    output.normal = mul((float3x3)world, normal);
    return output;
}
