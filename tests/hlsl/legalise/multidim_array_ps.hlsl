// A multidimensional global array (a constant table), indexed by a computed row.
static const float weights[2][3] = {
    { 0.25, 0.5, 0.25 },
    { 0.125, 0.75, 0.125 },
};

cbuffer Params : register(b0)
{
    int row;
};

float4 PSMain(float4 pos : SV_Position, float3 v : TEXCOORD0) : SV_Target
{
    int r = clamp(row, 0, 1);
    float s = weights[r][0] * v.x + weights[r][1] * v.y + weights[r][2] * v.z;
    return float4(s, s, s, 1.0);
}
