// A function whose body is a loop that returns: the loop's exit is unreachable, and a WGSL
// writer that emits the function's end as a bare `return` writes invalid WGSL.
cbuffer Params : register(b0)
{
    float threshold;
};

float4 firstAbove(float4 start)
{
    float4 v = start;
    do {
        if (v.x > threshold)
            return v;
        v += 0.125;
    } while (true);
}

float4 PSMain(float4 pos : SV_Position, float4 color : COLOR0) : SV_Target
{
    do {
        return firstAbove(color);
    } while (false);
}
