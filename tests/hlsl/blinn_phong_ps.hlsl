// A compact Blinn–Phong with a directional light, written with HLSL intrinsics.
cbuffer Lighting : register(b0)
{
    float3 lightDirection;
    float  shininess;
    float3 lightColor;
    float  ambient;
};

struct PSInput
{
    float4 position : SV_Position;
    float3 normal   : NORMAL;
    float3 viewDir  : TEXCOORD0;
};

float4 PSMain(PSInput input) : SV_Target
{
    float3 n = normalize(input.normal);
    float3 l = normalize(-lightDirection);
    float3 v = normalize(input.viewDir);
    float3 h = normalize(l + v);
    float diffuse = saturate(dot(n, l));
    float specular = diffuse > 0.0 ? pow(saturate(dot(n, h)), shininess) : 0.0;
    float3 color = lightColor * (ambient + diffuse) + specular;
    return float4(pow(color, 1.0 / 2.2), 1.0);
}
