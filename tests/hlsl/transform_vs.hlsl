// Column vectors: mul(matrix, vector), with a float4x4 from a cbuffer.
cbuffer Camera : register(b0)
{
    float4x4 viewProjection;
    float4x4 model;
};

struct VSInput
{
    float3 position : POSITION;
    float2 uv       : TEXCOORD0;
};

struct VSOutput
{
    float4 position : SV_Position;
    float2 uv       : TEXCOORD0;
};

VSOutput VSMain(VSInput input)
{
    VSOutput output;
    float4 world = mul(model, float4(input.position, 1.0));
    output.position = mul(viewProjection, world);
    output.uv = input.uv;
    return output;
}
