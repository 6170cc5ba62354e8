// The one light of every lit surface (lit.frag, avatar.frag), included by both: a hemisphere
// of sky above and warm ground below for the ambient, and one directional light (a high sun
// over the user's left shoulder) for shape. albedo: linear RGB; n: unit normal, stage space.
const vec3 kSky = vec3(0.62, 0.70, 0.82);
const vec3 kGround = vec3(0.30, 0.26, 0.22);
const vec3 kSunColour = vec3(1.00, 0.95, 0.85);
const vec3 kToSun = normalize(vec3(-0.35, 1.0, 0.45));

vec3 lightSurface(vec3 albedo, vec3 n) {
    vec3 ambient = mix(kGround, kSky, 0.5 + 0.5 * n.y);
    float diffuse = max(dot(n, kToSun), 0.0);
    return albedo * (0.6 * ambient + 0.65 * diffuse * kSunColour);
}
