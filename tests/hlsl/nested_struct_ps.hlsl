// Nested structs and a fixed-size array inside a cbuffer (HLSL packing rules).
struct Light
{
    float3 direction;
    float  intensity;
    float3 color;
};

struct Scene
{
    Light  lights[2];
    float3 ambient;
};

cbuffer SceneBuffer : register(b1)
{
    Scene scene;
};

struct PSInput
{
    float4 position : SV_Position;
    float3 normal   : NORMAL;
};

float4 PSMain(PSInput input) : SV_Target
{
    float3 n = normalize(input.normal);
    float3 color = scene.ambient;
    for (int i = 0; i < 2; ++i)
    {
        Light light = scene.lights[i];
        color += light.color * light.intensity * max(dot(n, -light.direction), 0.0);
    }
    return float4(color, 1.0);
}
