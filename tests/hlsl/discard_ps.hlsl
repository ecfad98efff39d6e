// Alpha test: clip() and discard.
cbuffer AlphaTest : register(b0)
{
    float threshold;
};

float4 PSMain(float4 position : SV_Position, float4 color : COLOR0) : SV_Target
{
    clip(color.a - threshold);
    if (color.r < 0.0)
    {
        discard;
    }
    return color;
}
