#!/usr/bin/env python3
"""Writes the glTF test fixtures: good files (every light type, spot defaults, outer = pi/2, nested
TRS and matrix transforms, every index and UV component type; .gltf with an external buffer and
with a data URI, and .glb) and hostile files, one guard each. Standard library only.
Run from anywhere: python3 tests/gltf/make_fixtures.py"""
import base64, copy, json, math, pathlib, struct

here = pathlib.Path(__file__).resolve().parent
good, hostile = here / 'good', here / 'hostile'
good.mkdir(exist_ok=True)
hostile.mkdir(exist_ok=True)
(hostile / 'a-directory.bin').mkdir(exist_ok=True)

def align(b):
    return b + b'\0' * (-len(b) % 4)

# Geometry: a unit quad in XY (normals left out: lightpack generates them), four ways.
buf = b''
views, accessors = [], []
def add_view(data, target=None):
    global buf
    buf = align(buf)
    v = {'buffer': 0, 'byteOffset': len(buf), 'byteLength': len(data)}
    if target: v['target'] = target
    buf += data
    views.append(v)
    return len(views) - 1
def add_accessor(view, ctype, count, typ, **extra):
    a = {'bufferView': view, 'componentType': ctype, 'count': count, 'type': typ}
    a.update(extra)
    accessors.append(a)
    return len(accessors) - 1

quad = [(-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0), (-0.5, 0.5, 0)]
pos = add_accessor(add_view(struct.pack('<12f', *sum(quad, ())), 34962), 5126, 4, 'VEC3',
                   min=[-0.5, -0.5, 0], max=[0.5, 0.5, 0])
uv_float = add_accessor(add_view(struct.pack('<8f', 0, 1, 1, 1, 1, 0, 0, 0), 34962), 5126, 4, 'VEC2')
# Two-byte elements need a 4-byte stride (vertex attributes are 4-byte aligned): padded.
uv_ubyte_view = add_view(struct.pack('<16B', 0, 255, 0, 0, 255, 255, 0, 0, 255, 0, 0, 0, 0, 0, 0, 0), 34962)
views[uv_ubyte_view]['byteStride'] = 4
uv_ubyte = add_accessor(uv_ubyte_view, 5121, 4, 'VEC2', normalized=True)
uv_ushort = add_accessor(add_view(struct.pack('<8H', 0, 65535, 65535, 65535, 65535, 0, 0, 0), 34962), 5123, 4, 'VEC2', normalized=True)
idx = [0, 1, 2, 0, 2, 3]
i_ubyte = add_accessor(add_view(struct.pack('<6B', *idx), 34963), 5121, 6, 'SCALAR')
i_ushort = add_accessor(add_view(struct.pack('<6H', *idx), 34963), 5123, 6, 'SCALAR')
i_uint = add_accessor(add_view(struct.pack('<6I', *idx), 34963), 5125, 6, 'SCALAR')
tri = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
tri_pos = add_accessor(add_view(struct.pack('<9f', *sum(tri, ())), 34962), 5126, 3, 'VEC3', min=[0, 0, 0], max=[1, 1, 0])
buf = align(buf)

s45 = math.sqrt(0.5)
doc = {
    'asset': {'version': '2.0', 'generator': 'lightpack tests/gltf/make_fixtures.py'},
    'extensionsUsed': ['KHR_lights_punctual'],
    'extensions': {'KHR_lights_punctual': {'lights': [
        {'type': 'point', 'color': [1, 0.5, 0.25], 'intensity': 3, 'range': 10},
        {'type': 'spot', 'spot': {}},                  # spot defaults (the validator wants the object)
        {'type': 'directional', 'color': [0.9, 0.9, 1], 'intensity': 2},
        {'type': 'spot', 'intensity': 5, 'spot': {'innerConeAngle': 0.5, 'outerConeAngle': math.pi / 2}},
    ]}},
    'scene': 0,
    'scenes': [{'nodes': [0, 4, 5, 6, 7, 8, 9, 10]}],
    'nodes': [
        {'name': 'root', 'translation': [1, 2, 3], 'rotation': [0, s45, 0, s45], 'children': [1, 3]},  # 0: T * Ry(90)
        {'name': 'child', 'translation': [0, 1, 0], 'scale': [2, 2, 2], 'children': [2]},              # 1
        {'name': 'point', 'extensions': {'KHR_lights_punctual': {'light': 0}}},                        # 2
        {'name': 'spot down', 'rotation': [-s45, 0, 0, s45], 'extensions': {'KHR_lights_punctual': {'light': 1}}},  # 3
        {'name': 'sun', 'rotation': [-math.sin(math.pi / 8), 0, 0, math.cos(math.pi / 8)],
         'extensions': {'KHR_lights_punctual': {'light': 2}}},                                          # 4
        {'name': 'wide spot', 'translation': [0, 5, 0], 'extensions': {'KHR_lights_punctual': {'light': 3}}},  # 5
        {'name': 'quad ubyte', 'mesh': 0, 'matrix': [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -2, 1]},  # 6
        {'name': 'quad ushort', 'mesh': 1, 'translation': [2, 0, -2]},                                   # 7
        {'name': 'quad uint', 'mesh': 2, 'translation': [-2, 0, -2]},                                    # 8
        {'name': 'triangle', 'mesh': 3, 'translation': [0, 2, -2]},                                      # 9
        {'name': 'camera', 'camera': 0, 'translation': [0, 1, 6]},                                       # 10
    ],
    'meshes': [
        {'primitives': [{'attributes': {'POSITION': pos, 'TEXCOORD_0': uv_float}, 'indices': i_ubyte, 'material': 0}]},
        {'primitives': [{'attributes': {'POSITION': pos, 'TEXCOORD_0': uv_ubyte}, 'indices': i_ushort, 'material': 0}]},
        {'primitives': [{'attributes': {'POSITION': pos, 'TEXCOORD_0': uv_ushort}, 'indices': i_uint}]},
        {'primitives': [{'attributes': {'POSITION': tri_pos}}]},
    ],
    'materials': [{'pbrMetallicRoughness': {'baseColorFactor': [0.8, 0.6, 0.4, 1], 'metallicFactor': 0.25,
                                            'roughnessFactor': 0.5}}],
    'cameras': [{'type': 'perspective', 'perspective': {'yfov': 0.8, 'znear': 0.1, 'zfar': 100}}],
    'accessors': accessors,
    'bufferViews': views,
    'buffers': [{'byteLength': len(buf), 'uri': 'lights.bin'}],
}

def write(path, d):
    path.write_text(json.dumps(d, indent=1) + '\n')

(good / 'lights.bin').write_bytes(buf)
write(good / 'lights.gltf', doc)
embedded = copy.deepcopy(doc)
embedded['buffers'][0]['uri'] = 'data:application/octet-stream;base64,' + base64.b64encode(buf).decode()
write(good / 'lights-embedded.gltf', embedded)
glb = copy.deepcopy(doc)
del glb['buffers'][0]['uri']
js = json.dumps(glb).encode()
js += b' ' * (-len(js) % 4)
(good / 'lights.glb').write_bytes(struct.pack('<III', 0x46546C67, 2, 12 + 8 + len(js) + 8 + len(buf))
                                  + struct.pack('<II', len(js), 0x4E4F534A) + js + struct.pack('<II', len(buf), 0x004E4942) + buf)

# Two cameras, named: a perspective one in front (the file's first, the scene's camera) and an
# orthographic one at a corner, turned 45° about +Y (lightpack render --camera all|N|NAME).
cameras = copy.deepcopy(embedded)
cameras['cameras'] = [{'name': 'front', 'type': 'perspective', 'perspective': {'yfov': 0.8, 'znear': 0.1, 'zfar': 100}},
                      {'name': 'corner', 'type': 'orthographic',
                       'orthographic': {'xmag': 4, 'ymag': 3, 'znear': 0.1, 'zfar': 50}}]
cameras['nodes'].append({'name': 'corner camera', 'camera': 1, 'translation': [5, 1, 3],
                         'rotation': [0, math.sin(math.pi / 8), 0, math.cos(math.pi / 8)]})  # its -Z: (-0.71, 0, -0.71)
cameras['scenes'][0]['nodes'].append(len(cameras['nodes']) - 1)
write(good / 'cameras.gltf', cameras)

# Lenient: a spot light without its "spot" object (the extension's text allows it; the Khronos
# validator and tinygltf 2.7 do not). lightpack reads it with the default cone angles.
lenient = here / 'lenient'
lenient.mkdir(exist_ok=True)
no_spot = copy.deepcopy(embedded)
del no_spot['extensions']['KHR_lights_punctual']['lights'][1]['spot']
write(lenient / 'spot-without-spot-object.gltf', no_spot)

# Hostile files: each the good embedded file with one thing broken. name -> (mutation)
def mutate(name, change):
    d = copy.deepcopy(embedded)
    change(d)
    write(hostile / (name + '.gltf'), d)

def set_uri(uri):
    def f(d): d['buffers'][0]['uri'] = uri
    return f
mutate('uri-absolute', set_uri('/etc/passwd'))
mutate('uri-escapes', set_uri('../good/lights.bin'))
mutate('uri-http', set_uri('http://example.com/lights.bin'))
mutate('uri-file-scheme', set_uri('file:///etc/passwd'))
mutate('uri-directory', set_uri('a-directory.bin'))
mutate('uri-missing', set_uri('no-such-file.bin'))
mutate('uri-data-not-base64', set_uri('data:application/octet-stream,plain'))
mutate('image-uri-escapes', lambda d: d.update(images=[{'uri': '../../../etc/x.png'}]))
mutate('accessor-past-view', lambda d: d['accessors'][pos].update(count=400))
mutate('accessor-offset-past-view', lambda d: d['accessors'][pos].update(byteOffset=1000))
mutate('view-past-buffer', lambda d: d['bufferViews'][d['accessors'][pos]['bufferView']].update(byteLength=100000))
mutate('view-index-invalid', lambda d: d['accessors'][pos].update(bufferView=99))
mutate('node-cycle', lambda d: d['nodes'][2].update(children=[1]))
mutate('node-self-child', lambda d: d['nodes'][2].update(children=[2]))
def deep(d):
    start = len(d['nodes'])
    for k in range(100):
        d['nodes'].append({'name': 'deep %d' % k, 'children': [start + k + 1] if k < 99 else []})
    d['scenes'][0]['nodes'].append(start)
mutate('node-depth-absurd', deep)
mutate('light-intensity-negative', lambda d: d['extensions']['KHR_lights_punctual']['lights'][0].update(intensity=-1))
mutate('light-range-zero', lambda d: d['extensions']['KHR_lights_punctual']['lights'][0].update(range=0))
mutate('light-inner-not-below-outer', lambda d: d['extensions']['KHR_lights_punctual']['lights'][3].update(
    spot={'innerConeAngle': 0.8, 'outerConeAngle': 0.8}))
mutate('light-outer-beyond-half-pi', lambda d: d['extensions']['KHR_lights_punctual']['lights'][3].update(
    spot={'innerConeAngle': 0.1, 'outerConeAngle': 2.0}))
mutate('light-type-unknown', lambda d: d['extensions']['KHR_lights_punctual']['lights'][0].update(type='area'))
mutate('light-index-invalid', lambda d: d['nodes'][2].update(extensions={'KHR_lights_punctual': {'light': 42}}))
mutate('mesh-index-invalid', lambda d: d['nodes'][6].update(mesh=17))
mutate('sparse-accessor', lambda d: d['accessors'][pos].update(sparse={'count': 1, 'indices': {'bufferView': 0, 'componentType': 5125},
                                                                       'values': {'bufferView': 0}}))
def bad_index(d):
    raw = struct.pack('<6B', 0, 1, 2, 0, 2, 200)
    d['buffers'].append({'byteLength': 8, 'uri': 'data:application/octet-stream;base64,' + base64.b64encode(raw + b'\0\0').decode()})
    d['bufferViews'].append({'buffer': 1, 'byteOffset': 0, 'byteLength': 6})
    d['accessors'].append({'bufferView': len(d['bufferViews']) - 1, 'componentType': 5121, 'count': 6, 'type': 'SCALAR'})
    d['meshes'][0]['primitives'][0]['indices'] = len(d['accessors']) - 1
mutate('index-out-of-range', bad_index)
mutate('indices-not-triangles', lambda d: d['accessors'][i_ubyte].update(count=5))
(hostile / 'non-finite-number.gltf').write_text(
    (hostile / 'uri-absolute.gltf').read_text().replace('"/etc/passwd"', embedded['buffers'][0]['uri'].join('""'))
    .replace('"translation": [\n    1,', '"translation": [\n    1e999,'))
(hostile / 'not-json.gltf').write_text('{"asset": {"version": "2.0"}, "nodes": [ }\n')
(hostile / 'glb-bad-magic.glb').write_bytes(b'gLTF' + (good / 'lights.glb').read_bytes()[4:])
(hostile / 'glb-truncated.glb').write_bytes((good / 'lights.glb').read_bytes()[:200])
print('fixtures written to', good, 'and', hostile)
