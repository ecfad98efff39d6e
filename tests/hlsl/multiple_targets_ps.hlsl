// Two render targets written through an output struct (SV_Target0, SV_Target1).
struct PSOutput
{
    float4 color  : SV_Target0;
    float4 normal : SV_Target1;
};

PSOutput PSMain(float4 position : SV_Position, float3 normal : NORMAL) : SV_Target
{
    PSOutput output;
    output.color = float4(1.0, 0.5, 0.25, 1.0);
    output.normal = float4(normalize(normal) * 0.5 + 0.5, 1.0);
    return output;
}
