// Overloads (the names glslang mangles), out and inout parameters.
float shade(float x) { return x * x; }
float3 shade(float3 x) { return x * 0.5; }

void split(float4 c, out float3 rgb, inout float a)
{
    rgb = c.rgb;
    a = a * c.a;
}

float4 PSMain(float4 position : SV_Position, float4 color : COLOR0) : SV_Target
{
    float3 rgb;
    float alpha = 1.0;
    split(color, rgb, alpha);
    return float4(shade(rgb), shade(alpha));
}
