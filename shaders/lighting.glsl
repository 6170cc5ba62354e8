// The one light of every lit surface, included by the two vertex shaders (scene.vert,
// skinned.vert) and lit.frag: a hemisphere of sky above and warm ground below for the ambient,
// and one directional light (a high sun over the user's left shoulder) for shape. n: unit
// normal, stage space. The light is linear in the albedo and depends on nothing but the normal,
// so it is worked out per vertex: exact on the room's flat faces (one normal a face), Gouraud on
// the avatar and the spheres, which have no highlight for it to miss. The fragment shaders then
// interpolate a colour instead of a position and a normal and light nothing (lavapipe shades
// every pixel on the processor: the fragments' work is most of the frame's).
const vec3 kSky = vec3(0.62, 0.70, 0.82);
const vec3 kGround = vec3(0.30, 0.26, 0.22);
const vec3 kSunColour = vec3(1.00, 0.95, 0.85);
const vec3 kToSun = normalize(vec3(-0.35, 1.0, 0.45));

// What a surface of unit albedo facing n sends back (multiply by the albedo, linear RGB).
vec3 lightOf(vec3 n) {
    vec3 ambient = mix(kGround, kSky, 0.5 + 0.5 * n.y);
    float diffuse = max(dot(n, kToSun), 0.0);
    return 0.6 * ambient + 0.65 * diffuse * kSunColour;
}
