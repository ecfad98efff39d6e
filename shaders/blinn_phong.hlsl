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

Lighting GetPointLight(PointLight light, float3 pos3D, float3 viewDir, float3 normal)
{
    Lighting OUT;
    OUT.Diffuse = float3(0.0, 0.0, 0.0);
    OUT.Specular = float3(0.0, 0.0, 0.0);
    if (light.diffusePower > 0.0)
    {
        float3 lightDir = light.position - pos3D; // from the surface to the light
        float distance = length(lightDir);
        lightDir = lightDir / distance;           // = normalize(lightDir)
        distance = distance * distance;           // inverse-square falloff

        float NdotL = dot(normal, lightDir);
        float diffuseIntensity = saturate(NdotL);
        OUT.Diffuse = diffuseIntensity * light.diffuseColor * light.diffusePower / distance;

        if (NdotL > 0.0)
        {
            float specularIntensity;
            if (mode == 1)
            {
                float3 R = reflect(-lightDir, normal);
                specularIntensity = pow(saturate(dot(R, viewDir)), specularHardness / 4.0);
            }
            else
            {
                float3 H = normalize(lightDir + viewDir); // the halfway vector
                specularIntensity = pow(saturate(dot(normal, H)), specularHardness);
            }
            OUT.Specular = specularIntensity * light.specularColor * light.specularPower / distance;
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
    float3 normal = normalize(input.normal);
    float3 viewDir = normalize(-input.viewPos);
    Lighting lit = GetPointLight(light, input.viewPos, viewDir, normal);
    float3 colorLinear = ambientColor
        + diffuseMaterial * lit.Diffuse
        + specularMaterial * lit.Specular;
    float3 colorGammaCorrected = pow(colorLinear, 1.0 / screenGamma);
    return float4(colorGammaCorrected, 1.0);
}
