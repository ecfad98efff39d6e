// Loops with attributes, a static const array and a while loop.
static const float weights[4] = { 0.1, 0.2, 0.3, 0.4 };

float4 PSMain(float4 position : SV_Position) : SV_Target
{
    float sum = 0.0;
    [unroll]
    for (int i = 0; i < 4; i++)
    {
        sum += weights[i];
    }
    int n = 0;
    [loop]
    while (n < 3)
    {
        sum *= 0.9;
        n++;
    }
    return float4(sum, sum, sum, 1.0);
}
