// `out` and `inout` parameters of struct and array type, and a function called twice.
struct Light
{
    float3 dir;
    float3 color;
};

cbuffer Frame : register(b0)
{
    float3 lightDir;
    float  intensity;
};

void makeLight(out Light l, float3 d, float k)
{
    l.dir = normalize(d);
    l.color = float3(1.0, 0.9, 0.8) * k;
}

void accumulate(inout float3 sum, Light l, float3 n)
{
    sum += l.color * saturate(dot(n, l.dir));
}

float4 PSMain(float4 pos : SV_Position, float3 normal : NORMAL) : SV_Target
{
    Light a;
    Light b;
    makeLight(a, lightDir, intensity);
    makeLight(b, -lightDir, intensity * 0.25);
    float3 sum = 0;
    accumulate(sum, a, normalize(normal));
    accumulate(sum, b, normalize(normal));
    return float4(sum, 1.0);
}
