attribute vec3 vertexPosition;
uniform mat4 worldMatrix;
uniform mat4 worldViewProjection;
varying vec3 worldPos;
void main() {
    worldPos = (worldMatrix * vec4(vertexPosition, 1.0)).xyz;
    gl_Position = worldViewProjection * vec4(vertexPosition, 1.0);
}
