attribute vec3 in_Position;
attribute vec3 in_Colour;
uniform mat4 ModelViewProjection;
varying vec3 ex_Colour;
void main() {
    ex_Colour = in_Colour;
    gl_Position = ModelViewProjection * vec4(in_Position, 1.0);
}
