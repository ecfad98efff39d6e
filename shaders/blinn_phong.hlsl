// halfway canonical shader: blinn_phong.hlsl
//
// HLSL (Shader Model 5 style) Blinn–Phong with a point light that has separate diffuse and
// specular power and an inverse-square falloff. The lighting function follows the HLSL
// example on Wikipedia's "Blinn–Phong reflection model" page (`PointLight`, `Lighting`,
// `GetPointLight`, `saturate`, `specularHardness`), completed so that it is the same model as
// blinn_phong.frag:
// - `OUT` starts at zero (the original leaves it undefined when the light is off);
// - no specular term where N·L <= 0 (the light is behind the surface);
// - `mode` 1 switches to Phong, (R·V)^(specularHardness/4) with R = reflect(-L, N);
// - an ambient term, and gamma correction with 1/screenGamma.
//
// Conventions: view space throughout (the eye at the origin, looking down -Z); column
// vectors, so positions are transformed with mul(matrix, vector); clip space is D3D's
// (z in [0, 1], y up). Entry points: `VSMain` (vertex) and `PSMain` (pixel).
// The defaults the host sets are the classic ones: light at (1, 1, 1), white diffuse and
// specular colour, diffuse and specular power 40, ambient (0.1, 0, 0), diffuse material
// (0.5, 0, 0), specular material white, specularHardness 16, screenGamma 2.2, mode 0.

struct PointLight
{
    float3 position;
    float3 diffuseColor;
    float  diffusePower;
    float3 specularColor;
    float  specularPower;
};

struct Lighting
{
    float3 Diffuse;
    float3 Specular;
};

cbuffer Transform : register(b0)
{
    float4x4 projection;
    float4x4 modelview;
    float4x4 normalMat;
};

cbuffer Material : register(b1)
{
    PointLight light;
    float3 ambientColor;
    float  specularHardness;
    float3 diffuseMaterial;
    float  screenGamma;
    float3 specularMaterial;
    int    mode;
};

struct VSInput
{
    float3 position : POSITION;
    float3 normal   : NORMAL;
};

struct VSOutput
{
    float4 position : SV_Position;
    float3 viewPos  : TEXCOORD0;
    float3 normal   : TEXCOORD1;
};

#if defined(HALFWAY_STABLE)
// Scaled by 4 / (the largest component) before squaring (no overflow or underflow in the
// dot product); smaller vectors (which a GPU may flush to zero) become the zero vector, and
// it stays zero: normalize(0) is undefined. The scale is 2^(2 - e) for m = 1.f * 2^e, made
// from m's bits (256 minus the biased exponent): a power of two scales exactly and costs no
// division; it is a normal float for every m above 2^-125. Branch-free: a scaled vector's
// largest component is at least 4, so |w|^2 >= 16 and the floor of 1 only ever acts on the
// zero vector.
float3 SafeUnit(float3 v)
{
    float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    float k = asfloat(0x80000000u - (asuint(m) & 0x7F800000u));
    float3 w = v * (m > 2.3509887e-38 ? k : 0.0); // 2^-125
    return w * rsqrt(max(dot(w, w), 1.0));
}
#define UNIT(v) SafeUnit(v)
// L + V of two unit (or zero) vectors is at most 2 long: only its zero needs a guard.
#define HALF_UNIT(v) ((v) * rsqrt(max(dot(v, v), 1e-30)))
// pow(x, s) is undefined for x = 0 and s <= 0: x^0 is 1; for s > 0, pow(0, s) is 0 as it
// stands. x is saturated by the caller.
#define GUARDED_POWER(x, s) ((s) > 0.0 ? pow(x, s) : 1.0)
#else
#define UNIT(v) normalize(v)
#define HALF_UNIT(v) normalize(v)
#define GUARDED_POWER(x, s) pow(x, s)
#endif

Lighting GetPointLight(PointLight light, float3 pos3D, float3 viewDir, float3 normal)
{
    Lighting OUT;
    OUT.Diffuse = float3(0.0, 0.0, 0.0);
    OUT.Specular = float3(0.0, 0.0, 0.0);
    if (light.diffusePower > 0.0)
    {
        float3 lightDir = light.position - pos3D; // from the surface to the light
#if defined(HALFWAY_STABLE)
        // The inverse square without squaring a large distance: 1 / reach^2 / |d / reach|^2,
        // with reach (the largest component) at least 0.01; the scaled vector is also the one
        // normalised (its length^2 floored at 2^-126, the smallest normal float: 0 stays 0), and
        // 1 / |d / reach|^2 (at most 1) is the square of its inverse length.
        float reach = max(max(max(abs(lightDir.x), abs(lightDir.y)), abs(lightDir.z)), 0.01);
        float inverseReach = 1.0 / reach;
        float3 scaled = lightDir * inverseReach;
        float scaled2 = dot(scaled, scaled);
        float inverseLength = rsqrt(max(scaled2, 1.1754944e-38));
        float falloff = inverseReach * inverseReach * min(inverseLength * inverseLength, 1.0);
        lightDir = scaled * inverseLength;
#else
        float distance = length(lightDir);
        lightDir = lightDir / distance;           // = normalize(lightDir)
        distance = distance * distance;           // inverse-square falloff
#endif

        float NdotL = dot(normal, lightDir);
        float diffuseIntensity = saturate(NdotL);
#if defined(HALFWAY_STABLE)
        // Colours and powers at most 65504, the scalar factors first.
        OUT.Diffuse = min(light.diffuseColor, 65504.0)
            * (diffuseIntensity * (min(light.diffusePower, 65504.0) * falloff));
#else
        OUT.Diffuse = diffuseIntensity * light.diffuseColor * light.diffusePower / distance;
#endif

        if (NdotL > 0.0)
        {
            float specularIntensity;
            if (mode == 1)
            {
                float3 R = reflect(-lightDir, normal);
                specularIntensity = GUARDED_POWER(saturate(dot(R, viewDir)), specularHardness / 4.0);
            }
            else
            {
                float3 H = HALF_UNIT(lightDir + viewDir); // the halfway vector
                specularIntensity = GUARDED_POWER(saturate(dot(normal, H)), specularHardness);
            }
#if defined(HALFWAY_STABLE)
            OUT.Specular = min(light.specularColor, 65504.0)
                * (specularIntensity * (min(light.specularPower, 65504.0) * falloff));
#else
            OUT.Specular = specularIntensity * light.specularColor * light.specularPower / distance;
#endif
        }
    }
    return OUT;
}

VSOutput VSMain(VSInput input)
{
    VSOutput output;
    float4 viewPos4 = mul(modelview, float4(input.position, 1.0));
    output.viewPos = viewPos4.xyz / viewPos4.w;
    output.normal = mul(normalMat, float4(input.normal, 0.0)).xyz;
    output.position = mul(projection, viewPos4);
    return output;
}

float4 PSMain(VSOutput input) : SV_Target
{
    float3 normal = UNIT(input.normal);
    float3 viewDir = UNIT(-input.viewPos);
    Lighting lit = GetPointLight(light, input.viewPos, viewDir, normal);
#if defined(HALFWAY_STABLE)
    // Colours at most 65504, the sum clamped to [0, 65504] (which bounds the ambient colour).
    float3 colorLinear = clamp(ambientColor
        + min(diffuseMaterial, 65504.0) * lit.Diffuse
        + min(specularMaterial, 65504.0) * lit.Specular, 0.0, 65504.0);
#else
    float3 colorLinear = ambientColor
        + diffuseMaterial * lit.Diffuse
        + specularMaterial * lit.Specular;
#endif
    float3 colorGammaCorrected = pow(colorLinear, 1.0 / screenGamma);
    return float4(colorGammaCorrected, 1.0);
}
