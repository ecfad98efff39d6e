// An array of textures indexed by constants, and a sampler array.
Texture2D    layers[2]   : register(t0);
SamplerState samplers[2] : register(s0);

float4 PSMain(float4 pos : SV_Position, float2 uv : TEXCOORD0) : SV_Target
{
    float4 a = layers[0].Sample(samplers[0], uv);
    float4 b = layers[1].Sample(samplers[1], uv);
    return a * 0.75 + b * 0.25;
}
