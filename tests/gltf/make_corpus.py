#!/usr/bin/env python3
"""Writes tests/gltf/corpus/: one small glTF per material feature lightpack reads, each one
self-contained (buffers and PNG textures as data URIs) and each made so that a renderer that
ignores the feature draws a visibly different picture (tests/gl/gltf_corpus_gl_test.cpp samples
it). Every file has an orthographic camera looking down -Z at quads in the XY plane and a
directional light shining along -Z. Standard library only.
Run from anywhere: python3 tests/gltf/make_corpus.py"""
import base64, json, pathlib, struct, zlib

out = pathlib.Path(__file__).resolve().parent / 'corpus'
out.mkdir(exist_ok=True)

RED, GREEN, BLUE, WHITE = (255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (255, 255, 255, 255)


def png(width, height, pixels):
    """An RGBA8 PNG (no filtering) of `pixels`, rows top first."""
    raw = b''.join(b'\0' + bytes(sum(pixels[y * width:(y + 1) * width], ())) for y in range(height))
    def chunk(kind, data):
        return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', zlib.crc32(kind + data) & 0xffffffff)
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, 8, 6, 0, 0, 0)) +
            chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))


def data_uri(mime, data):
    return 'data:%s;base64,%s' % (mime, base64.b64encode(data).decode())


class Doc:
    """A glTF document under construction: one buffer, quads, materials, textures."""

    def __init__(self, name):
        self.name, self.buf = name, b''
        self.d = {
            'asset': {'version': '2.0', 'generator': 'lightpack tests/gltf/make_corpus.py'},
            'extensionsUsed': ['KHR_lights_punctual'],
            'extensions': {'KHR_lights_punctual': {'lights': [{'type': 'directional', 'intensity': 2}]}},
            'scene': 0, 'scenes': [{'nodes': [0, 1]}],
            'nodes': [{'name': 'camera', 'camera': 0, 'translation': [0, 0, 5]},
                      {'name': 'sun', 'extensions': {'KHR_lights_punctual': {'light': 0}}}],
            'cameras': [{'type': 'orthographic', 'orthographic': {'xmag': 2, 'ymag': 1, 'znear': 0.1, 'zfar': 20}}],
            'meshes': [], 'materials': [], 'accessors': [], 'bufferViews': [], 'buffers': [],
        }

    def view(self, data, target):
        self.buf += b'\0' * (-len(self.buf) % 4)
        self.d['bufferViews'].append({'buffer': 0, 'byteOffset': len(self.buf), 'byteLength': len(data), 'target': target})
        self.buf += data
        return len(self.d['bufferViews']) - 1

    def accessor(self, fmt, values, count, typ, target=34962, ctype=5126, **extra):
        a = {'bufferView': self.view(struct.pack('<' + fmt, *values), target), 'componentType': ctype,
             'count': count, 'type': typ}
        a.update(extra)
        self.d['accessors'].append(a)
        return len(self.d['accessors']) - 1

    def quad(self, x0, y0, x1, y1, z, material, uv=((0, 1), (1, 1), (1, 0), (0, 0)), facing=1, extra=None):
        """A quad over [x0, x1] x [y0, y1] at depth z facing +Z (facing -1: -Z), uv at its corners
        (bottom-left, bottom-right, top-right, top-left), drawn by a node of its own."""
        corners = [(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)]
        attributes = {
            'POSITION': self.accessor('12f', sum(corners, ()), 4, 'VEC3', min=[x0, y0, z], max=[x1, y1, z]),
            'NORMAL': self.accessor('12f', (0, 0, facing) * 4, 4, 'VEC3'),
            'TEXCOORD_0': self.accessor('8f', sum(uv, ()), 4, 'VEC2'),
        }
        attributes.update(extra or {})
        order = (0, 1, 2, 0, 2, 3) if facing > 0 else (0, 2, 1, 0, 3, 2)
        indices = self.accessor('6H', order, 6, 'SCALAR', target=34963, ctype=5123)
        self.d['meshes'].append({'primitives': [{'attributes': attributes, 'indices': indices, 'material': material}]})
        self.d['nodes'].append({'mesh': len(self.d['meshes']) - 1})
        self.d['scenes'][0]['nodes'].append(len(self.d['nodes']) - 1)

    def material(self, **m):
        self.d['materials'].append(m)
        return len(self.d['materials']) - 1

    def texture(self, width, height, pixels, sampler=None):
        d = self.d
        d.setdefault('images', []).append({'uri': data_uri('image/png', png(width, height, pixels))})
        t = {'source': len(d['images']) - 1}
        if sampler is not None:
            d.setdefault('samplers', []).append(sampler)
            t['sampler'] = len(d['samplers']) - 1
        d.setdefault('textures', []).append(t)
        return len(d['textures']) - 1

    def use(self, extension):
        if extension not in self.d['extensionsUsed']:
            self.d['extensionsUsed'].append(extension)

    def write(self):
        self.d['buffers'] = [{'byteLength': len(self.buf), 'uri': data_uri('application/octet-stream', self.buf)}]
        (out / (self.name + '.gltf')).write_text(json.dumps(self.d, indent=1) + '\n')


def pbr(base=(1, 1, 1, 1), metallic=0.0, roughness=1.0, **more):
    m = {'pbrMetallicRoughness': {'baseColorFactor': list(base), 'metallicFactor': metallic, 'roughnessFactor': roughness}}
    m.update(more)
    return m


NEAREST = {'magFilter': 9728, 'minFilter': 9728}
STRIPES = [RED, GREEN, BLUE, WHITE]  # a 4 x 1 texture: u in [0, 1/4) red, then green, blue, white

# Metalness from the texture (a Blender export): metallicFactor 1 everywhere, the texture's blue
# channel 0 on the left half (a brown dielectric), 255 on the right (a metal).
doc = Doc('metal-from-texture')
mr = doc.texture(2, 1, [(0, 128, 0, 255), (0, 128, 255, 255)], NEAREST)
doc.quad(-2, -1, 2, 1, 0, doc.material(**pbr((0.6, 0.35, 0.15, 1), 1.0, 1.0)))
doc.d['materials'][0]['pbrMetallicRoughness']['metallicRoughnessTexture'] = {'index': mr}
doc.write()

# Alpha mask: a white quad in front whose texture's alpha is 0.2 on the left, 0.8 on the right,
# cut off at 0.5, over a red quad: red shows through on the left only.
doc = Doc('alpha-mask')
cut = doc.texture(2, 1, [(255, 255, 255, 51), (255, 255, 255, 204)], NEAREST)
doc.quad(-2, -1, 2, 1, 0, doc.material(**pbr((1, 0, 0, 1))))
doc.quad(-2, -1, 2, 1, 1, doc.material(**pbr(alphaMode='MASK', alphaCutoff=0.5)))
doc.d['materials'][1]['pbrMetallicRoughness']['baseColorTexture'] = {'index': cut}
doc.write()

# Alpha blend: a green quad of alpha 0.25 over a red one: 1/4 green, 3/4 red.
doc = Doc('alpha-blend')
doc.quad(-2, -1, 2, 1, 0, doc.material(**pbr((1, 0, 0, 1))))
doc.quad(-2, -1, 2, 1, 1, doc.material(**pbr((0, 1, 0, 0.25), alphaMode='BLEND')))
doc.write()

# Double-sided: two quads that face away from the camera; the left one is double-sided (drawn,
# lit through its flipped normal), the right one is not (culled: black).
doc = Doc('double-sided')
doc.quad(-2, -1, 0, 1, 0, doc.material(**pbr(doubleSided=True)), facing=-1)
doc.quad(0, -1, 2, 1, 0, doc.material(**pbr()), facing=-1)
doc.write()

# Wrap modes: three quads with u from 0 to 2 over four stripes, sampled nearest with repeat,
# clamp-to-edge and mirrored-repeat. At u = 1.375: green (repeat), white (clamp), blue (mirror).
doc = Doc('wrap-modes')
for i, wrap in enumerate((10497, 33071, 33648)):
    tex = doc.texture(4, 1, STRIPES, dict(NEAREST, wrapS=wrap, wrapT=10497))
    y0 = 1 - (i + 1) * 2 / 3
    doc.quad(-2, y0, 2, y0 + 2 / 3, 0, doc.material(**pbr()), uv=((0, 1), (2, 1), (2, 0), (0, 0)))
    doc.d['materials'][-1]['pbrMetallicRoughness']['baseColorTexture'] = {'index': tex}
doc.write()

# KHR_texture_transform: u' = 0.5 u + 0.25 (scale 0.5, offset 0.25): the quad shows the green
# and blue stripes only, each over half of it.
doc = Doc('texture-transform')
tex = doc.texture(4, 1, STRIPES, NEAREST)
doc.quad(-2, -1, 2, 1, 0, doc.material(**pbr()))
doc.d['materials'][0]['pbrMetallicRoughness']['baseColorTexture'] = {
    'index': tex, 'extensions': {'KHR_texture_transform': {'offset': [0.25, 0], 'scale': [0.5, 1]}}}
doc.use('KHR_texture_transform')
doc.write()

# TEXCOORD_1: TEXCOORD_0 is 0 everywhere (red), TEXCOORD_1 spans the stripes; the base colour
# texture asks for set 1, so the quad shows all four stripes.
doc = Doc('texcoord-1')
tex = doc.texture(4, 1, STRIPES, NEAREST)
uv1 = doc.accessor('8f', (0, 1, 1, 1, 1, 0, 0, 0), 4, 'VEC2')
doc.quad(-2, -1, 2, 1, 0, doc.material(**pbr()), uv=((0, 0),) * 4, extra={'TEXCOORD_1': uv1})
doc.d['materials'][0]['pbrMetallicRoughness']['baseColorTexture'] = {'index': tex, 'texCoord': 1}
doc.write()

# COLOR_0: red at the left corners, blue at the right, on a white material.
doc = Doc('vertex-colors')
colors = doc.accessor('16f', (1, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1), 4, 'VEC4')
doc.quad(-2, -1, 2, 1, 0, doc.material(**pbr()), extra={'COLOR_0': colors})
doc.write()

# KHR_materials_emissive_strength: emissive (1, 0.5, 0.25) x 4 on a black material, no light.
doc = Doc('emissive-strength')
doc.d['extensions']['KHR_lights_punctual']['lights'][0]['intensity'] = 0
doc.quad(-2, -1, 2, 1, 0, doc.material(**pbr((0, 0, 0, 1)), emissiveFactor=[1, 0.5, 0.25],
                                      extensions={'KHR_materials_emissive_strength': {'emissiveStrength': 4}}))
doc.use('KHR_materials_emissive_strength')
doc.write()

# KHR_materials_unlit: the stripes at half strength (baseColorFactor 0.5) under the corpus's light
# of 2 lux, with the extension's suggested fallback (metallic 0, roughness 0.9): unlit, each stripe
# is exactly 0.5 x its colour; lit as the fallback, a rough dielectric, it would be about 0.3 x.
doc = Doc('unlit')
tex = doc.texture(4, 1, STRIPES, NEAREST)
doc.quad(-2, -1, 2, 1, 0, doc.material(**pbr((0.5, 0.5, 0.5, 1), 0.0, 0.9), extensions={'KHR_materials_unlit': {}}))
doc.d['materials'][0]['pbrMetallicRoughness']['baseColorTexture'] = {'index': tex}
doc.use('KHR_materials_unlit')
doc.write()

# KHR_materials_ior: two black dielectrics of roughness 0.5 lit head-on, so that all they show is
# the Fresnel reflection of F0: the left one at glTF's default ior 1.5 (F0 = 0.04), the right one
# at ior 2 (F0 = ((2 - 1) / (2 + 1))^2 = 1/9): 25/9 times as bright.
doc = Doc('ior')
doc.quad(-2, -1, 0, 1, 0, doc.material(**pbr((0, 0, 0, 1), 0.0, 0.5)))
doc.quad(0, -1, 2, 1, 0, doc.material(**pbr((0, 0, 0, 1), 0.0, 0.5), extensions={'KHR_materials_ior': {'ior': 2.0}}))
doc.use('KHR_materials_ior')
doc.write()

# KHR_materials_specular: the same pair; the right one has specularFactor 0.5 and
# specularColorFactor (1, 0.5, 0.25): F0 = 0.04 x 0.5 x (1, 0.5, 0.25), F90 = 0.5, so head-on it
# is (0.5, 0.25, 0.125) times the left one.
doc = Doc('specular')
doc.quad(-2, -1, 0, 1, 0, doc.material(**pbr((0, 0, 0, 1), 0.0, 0.5)))
doc.quad(0, -1, 2, 1, 0, doc.material(**pbr((0, 0, 0, 1), 0.0, 0.5), extensions={
    'KHR_materials_specular': {'specularFactor': 0.5, 'specularColorFactor': [1, 0.5, 0.25]}}))
doc.use('KHR_materials_specular')
doc.write()

# KHR_materials_clearcoat: the same pair; the right one under a clear coat of roughness 0.3. Head-on
# the coat's weight is clearcoatFactor x 0.04 and its lobe Vis D = 0.25 / (pi 0.09^4), the base's
# (roughness 0.5) 0.04 x 0.25 / (pi 0.25^2): right / left = 0.96 + 0.04 x 0.25 / 0.0081 / 0.16 = 8.676.
doc = Doc('clearcoat')
doc.quad(-2, -1, 0, 1, 0, doc.material(**pbr((0, 0, 0, 1), 0.0, 0.5)))
doc.quad(0, -1, 2, 1, 0, doc.material(**pbr((0, 0, 0, 1), 0.0, 0.5), extensions={
    'KHR_materials_clearcoat': {'clearcoatFactor': 1.0, 'clearcoatRoughnessFactor': 0.3}}))
doc.use('KHR_materials_clearcoat')
doc.write()

# KHR_materials_specular's textures: the same black pair under one 1 x 1 specularTexture (alpha
# 128: the weight 128/255) and one specularColorTexture (sRGB (255, 188, 0): the tint
# (1, 0.50289, 0) in linear, where a linear read would give 0.737), on the right only:
# right / left = 128/255 x the tint.
doc = Doc('specular-textures')
weight = doc.texture(1, 1, [(255, 255, 255, 128)])
tint = doc.texture(1, 1, [(255, 188, 0, 255)])
doc.quad(-2, -1, 0, 1, 0, doc.material(**pbr((0, 0, 0, 1), 0.0, 0.5)))
doc.quad(0, -1, 2, 1, 0, doc.material(**pbr((0, 0, 0, 1), 0.0, 0.5), extensions={
    'KHR_materials_specular': {'specularTexture': {'index': weight}, 'specularColorTexture': {'index': tint}}}))
doc.use('KHR_materials_specular')
doc.write()

# KHR_materials_clearcoat's factor and roughness textures: both quads coated (factor 1, roughness
# 1); the right one's clearcoatTexture (R = 128: the coat 128/255) and clearcoatRoughnessTexture
# (G = 77: roughness 77/255) make its coat thinner and smoother.
doc = Doc('clearcoat-textures')
coat = doc.texture(1, 1, [(128, 0, 0, 255)])
smooth = doc.texture(1, 1, [(0, 77, 0, 255)])
coated = {'clearcoatFactor': 1.0, 'clearcoatRoughnessFactor': 1.0}
doc.quad(-2, -1, 0, 1, 0, doc.material(**pbr((0, 0, 0, 1), 0.0, 0.5), extensions={'KHR_materials_clearcoat': dict(coated)}))
doc.quad(0, -1, 2, 1, 0, doc.material(**pbr((0, 0, 0, 1), 0.0, 0.5), extensions={'KHR_materials_clearcoat': dict(
    coated, clearcoatTexture={'index': coat}, clearcoatRoughnessTexture={'index': smooth})}))
doc.use('KHR_materials_clearcoat')
doc.write()

# KHR_materials_clearcoat's normal texture: both quads coated (roughness 0.5); the right one's coat
# normal map (one texel (140, 160, 245): tangent-space (0.098, 0.255, 0.922), +X along u, +Y up the
# image) tilts the coat, not the base, towards +x and +y; its scale 1.
doc = Doc('clearcoat-normal')
tilt = doc.texture(1, 1, [(140, 160, 245, 255)])
coated = {'clearcoatFactor': 1.0, 'clearcoatRoughnessFactor': 0.5}
doc.quad(-2, -1, 0, 1, 0, doc.material(**pbr((0, 0, 0, 1), 0.0, 0.5), extensions={'KHR_materials_clearcoat': dict(coated)}))
# A normal map needs a tangent space (the Khronos validator's MESH_PRIMITIVE_NO_TANGENT_SPACE when
# only the coat has one): TANGENT +x, w 1, as the uvs run.
tangents = {'TANGENT': doc.accessor('16f', (1, 0, 0, 1) * 4, 4, 'VEC4')}
doc.quad(0, -1, 2, 1, 0, doc.material(**pbr((0, 0, 0, 1), 0.0, 0.5), extensions={'KHR_materials_clearcoat': dict(
    coated, clearcoatNormalTexture={'index': tilt, 'scale': 1.0})}), extra=tangents)
doc.use('KHR_materials_clearcoat')
doc.write()

# KHR_materials_variants: the left quad is red, and blue under the variant "blue", white under
# "white"; the right quad is green under every variant (no mapping).
doc = Doc('materials-variants')
red, green = doc.material(**pbr((1, 0, 0, 1)), name='red'), doc.material(**pbr((0, 1, 0, 1)), name='green')
blue, white = doc.material(**pbr((0, 0, 1, 1)), name='blue'), doc.material(**pbr((1, 1, 1, 1)), name='white')
doc.quad(-2, -1, 0, 1, 0, red)
doc.d['meshes'][-1]['primitives'][0]['extensions'] = {'KHR_materials_variants': {'mappings': [
    {'material': blue, 'variants': [0]}, {'material': white, 'variants': [1]}]}}
doc.quad(0, -1, 2, 1, 0, green)
doc.d['extensions']['KHR_materials_variants'] = {'variants': [{'name': 'blue'}, {'name': 'white'}]}
doc.use('KHR_materials_variants')
doc.write()

# Extensions lightpack does not read (transmission, volume, sheen): drawn as if absent (the right
# quad is the left one's plain red), and written back unchanged by convert, with their textures:
# one only they use (a clamped sampler of its own), one the base colour shares.
doc = Doc('kept-extensions')
shared = doc.texture(1, 1, [(255, 255, 255, 255)])
only = doc.texture(2, 1, [(255, 0, 0, 255), (0, 255, 0, 255)], {'wrapS': 33071, 'wrapT': 33071})
doc.quad(-2, -1, 0, 1, 0, doc.material(**pbr((1, 0, 0, 1))))
doc.quad(0, -1, 2, 1, 0, doc.material(**pbr((1, 0, 0, 1)), extensions={
    'KHR_materials_transmission': {'transmissionFactor': 0.5, 'transmissionTexture': {'index': only}},
    'KHR_materials_volume': {'thicknessFactor': 0.1, 'thicknessTexture': {'index': only, 'texCoord': 0},
                             'attenuationDistance': 2.0, 'attenuationColor': [1.0, 0.5, 0.25]},
    'KHR_materials_sheen': {'sheenColorFactor': [1.0, 1.0, 1.0], 'sheenColorTexture': {'index': shared},
                            'sheenRoughnessFactor': 0.5}}))
doc.d['materials'][-1]['pbrMetallicRoughness']['baseColorTexture'] = {'index': shared}
for extension in ('KHR_materials_transmission', 'KHR_materials_volume', 'KHR_materials_sheen'):
    doc.use(extension)
doc.write()

print('corpus written to', out)
