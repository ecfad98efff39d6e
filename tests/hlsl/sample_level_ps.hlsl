// Texture sampling with an explicit level and an integer texel load.
Texture2D    heightMap    : register(t1);
SamplerState pointSampler : register(s1);

float4 PSMain(float4 position : SV_Position, float2 uv : TEXCOORD0) : SV_Target
{
    float h = heightMap.SampleLevel(pointSampler, uv, 0.0).r;
    float l = heightMap.Load(int3(int2(position.xy), 0)).r;
    return float4(h, l, 0.0, 1.0);
}
