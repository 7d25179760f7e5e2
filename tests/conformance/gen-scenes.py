#!/usr/bin/env python3
"""Writes the conformance scenes tests/conformance/*.scene (and equivalent/*.scene).

The scene files are what the suite runs and what is committed; this script is how they were made
(tessellated planes, half-pipes and primitive layouts are tedious by hand). Edit a scene here and
run `python3 tests/conformance/gen-scenes.py`; only Python 3's standard library is needed, and only
to regenerate, not to run the suite.
"""
import math, os
OUT = os.path.dirname(os.path.abspath(__file__))

def fmt(v):
    s = '%.5f' % v
    s = s.rstrip('0').rstrip('.')
    if s in ('-0', ''): s = '0'
    return s

def V(*a): return ' '.join(fmt(x) for x in a)

def grid(x0, x1, y0, y1, nx, ny, z=0.0, normal=(0, 0, 1), colorf=None):
    """A plane z = const from (x0,y0) to (x1,y1) as ny triangle strips (CCW seen from +z)."""
    out = []
    for j in range(ny):
        ya = y0 + (y1 - y0) * j / ny
        yb = y0 + (y1 - y0) * (j + 1) / ny
        out.append('begin triangle_strip')
        for i in range(nx + 1):
            x = x0 + (x1 - x0) * i / nx
            for y in (yb, ya):
                if colorf: out.append('color ' + V(*colorf(x, y)))
                out.append('normal ' + V(*normal))
                out.append('vertex ' + V(x, y, z))
        out.append('end')
    return '\n'.join(out)

def floor(x0, x1, z0, z1, nx, nz, y=0.0, colorf=None):
    """A plane y = const (normal +y) as triangle strips, CCW seen from above when z0 < z1."""
    out = []
    for j in range(nz):
        za = z0 + (z1 - z0) * j / nz
        zb = z0 + (z1 - z0) * (j + 1) / nz
        out.append('begin triangle_strip')
        for i in range(nx + 1):
            x = x0 + (x1 - x0) * i / nx
            for zz in (za, zb):
                if colorf: out.append('color ' + V(*colorf(x, zz)))
                out.append('normal 0 1 0')
                out.append('vertex ' + V(x, y, zz))
        out.append('end')
    return '\n'.join(out)

def halfpipe(r, h, n, front_open):
    """Half a cylinder around the y axis, outward normals, CCW seen from outside. front_open: the
    open side faces +z (the viewer sees the inside, i.e. back faces); else the outside faces +z."""
    out = ['begin quad_strip']
    a0, a1 = (math.pi, 2 * math.pi) if front_open else (0.0, math.pi)
    for i in range(n + 1):
        a = a1 - (a1 - a0) * i / n
        c, s = math.cos(a), math.sin(a)
        out.append('normal ' + V(c, 0, s))
        out.append('vertex ' + V(r * c, h / 2, r * s))
        out.append('normal ' + V(c, 0, s))
        out.append('vertex ' + V(r * c, -h / 2, r * s))
    out.append('end')
    return '\n'.join(out)

PERSP = '''size 160 120
matrix_mode projection
perspective 40 1.333333 1 30
matrix_mode modelview
lookat 0 0 6 0 0 0 0 1 0
enable depth_test
'''
scenes = {}
def S(name, text): scenes[name] = text.strip('\n') + '\n'

S('01-light-ambient', '''
# covers: the per-light ambient term (a_m * a_i) of two lights whose diffuse and specular are black,
#         added per channel; global ambient set to 0; light1's default black diffuse.
''' + PERSP + '''
enable lighting
light_model ambient 0 0 0 1
enable light0
light 0 ambient 0.35 0.2 0.15 1
light 0 diffuse 0 0 0 1
light 0 specular 0 0 0 1
enable light1
light 1 ambient 0.12 0.26 0.32 1
material front ambient 0.9 0.8 0.6 1
translate -1 0 0
sphere 1.2 32 16
translate 2.2 0 0
material front ambient 0.4 0.6 0.8 1
cube 1.4
''')

S('02-light-model-ambient', '''
# covers: light_model ambient (coloured global ambient times material ambient), with a dim
#         directional light0 so the shape is visible; material ambient per object.
''' + PERSP + '''
enable lighting
light_model ambient 0.35 0.15 0.28 1
enable light0
light 0 position 0 1 1 0
light 0 diffuse 0.3 0.3 0.3 1
material front_and_back ambient 0.85 0.95 0.65 1
material front_and_back diffuse 0.6 0.6 0.6 1
rotate 30 1 0 0
torus 0.45 1.4 24 40
''')

S('03-diffuse-directional', '''
# covers: light diffuse with a directional light (w = 0), Lambert n.L on curved and flat faces,
#         default material ambient/diffuse, default global ambient 0.2, coloured diffuse light.
''' + PERSP + '''
enable lighting
enable light0
light 0 position -1 1 1 0
light 0 diffuse 1 0.9 0.7 1
material front diffuse 0.8 0.6 0.4 1
push
translate -1.5 0.3 0
sphere 0.9 32 16
pop
push
translate 1.4 0.3 0
rotate 35 1 1 0
cube 1.2
pop
push
translate 0 -1 0.5
rotate -60 1 0 0
torus 0.25 0.7 16 32
pop
''')

S('04-specular-infinite', '''
# covers: light specular and material specular with the infinite viewer (Blinn-Phong n.h with
#         h = L + (0,0,1)), shininess 5, 30 and 120, specular zero where n.L <= 0.
''' + PERSP + '''
enable lighting
enable light0
light 0 position 1 1 2 0
light 0 specular 0.9 0.9 0.8 1
material front diffuse 0.4 0.15 0.2 1
material front specular 0.9 0.9 0.9 1
material front shininess 5
push
translate -1.7 0 0
sphere 0.8 40 20
pop
material front shininess 30
sphere 0.8 40 20
material front shininess 120
push
translate 1.7 0 0
sphere 0.8 40 20
pop
''')

S('05-local-viewer', '''
# covers: light_model local_viewer 1 (h from the vector to the eye), a positional light, the
#         specular highlight moving across a tessellated plane and two spheres.
''' + PERSP + '''
enable lighting
light_model local_viewer 1
enable light0
light 0 position 0.5 1.5 2 1
light 0 specular 1 1 1 1
material front diffuse 0.25 0.35 0.6 1
material front specular 0.8 0.8 0.8 1
material front shininess 24
push
translate 0 -0.5 0
rotate -70 1 0 0
''' + grid(-3, 3, -2, 2, 24, 16) + '''
pop
push
translate -1.2 0.3 0.4
sphere 0.6 32 16
translate 2.4 0 0
sphere 0.6 32 16
pop
''')

S('06-positional-light', '''
# covers: light position with w = 1 (positional: L varies per vertex) close to a tessellated plane,
#         and light1 at a homogeneous position with w = 2 (the point x/w); diffuse fall-off.
''' + PERSP + '''
enable lighting
light_model ambient 0.05 0.05 0.05 1
enable light0
light 0 position -1.2 0.6 0.8 1
light 0 diffuse 1 0.8 0.5 1
enable light1
light 1 position 2.4 -1 1.2 2
light 1 diffuse 0.4 0.7 1 1
material front diffuse 0.9 0.9 0.9 1
''' + grid(-3, 3, -2.2, 2.2, 30, 22) + '''
''')

S('07-light-modelview', '''
# covers: light positions and spot directions transformed by the modelview current when they are
#         set: light0 as a headlight (set under the identity, before lookat), light1 in the world
#         (after lookat), light2 inside push/rotate/pop with a spot direction rotated with it.
size 160 120
matrix_mode projection
perspective 40 1.333333 1 30
matrix_mode modelview
enable depth_test
enable lighting
light_model ambient 0 0 0 1
enable light0
light 0 position 0 0 1 0
light 0 diffuse 0.35 0.35 0.35 1
lookat 2 2 6 0 0 0 0 1 0
enable light1
light 1 position 4 0 0 0
light 1 diffuse 0.8 0.2 0.1 1
push
rotate -90 1 0 0
enable light2
light 2 position 0 0 4 1
light 2 spot_direction 0 0 -1
light 2 spot_cutoff 15
light 2 spot_exponent 2
light 2 diffuse 0.1 0.6 0.9 1
pop
material front diffuse 1 1 1 1
sphere 1.3 48 24
''')

S('08-spot-cutoff', '''
# covers: light spot_cutoff (25 degrees) with spot_exponent 0: a hard-edged cone on a finely
#         tessellated plane (per-vertex: the edge follows the vertices), spot_direction; a second
#         spotlight with cutoff 60.
''' + PERSP + '''
enable lighting
light_model ambient 0.1 0.1 0.1 1
enable light0
light 0 position -0.9 0.3 2.5 1
light 0 spot_direction 0 0 -1
light 0 spot_cutoff 25
light 0 diffuse 1 0.85 0.6 1
enable light1
light 1 position 1.5 -0.6 1.5 1
light 1 spot_direction -0.25 0.2 -1
light 1 spot_cutoff 60
light 1 diffuse 0.3 0.5 0.9 1
material front diffuse 0.9 0.9 0.9 1
''' + grid(-3, 3, -2.2, 2.2, 40, 30) + '''
''')

S('09-spot-exponent', '''
# covers: light spot_exponent 3 and 40 (the cos^e fall-off), a spot_direction that is not unit
#         length (GL normalises it), spot cutoffs 50 and 180 with an exponent (180: no spot at all).
''' + PERSP + '''
enable lighting
light_model ambient 0.05 0.05 0.05 1
enable light0
light 0 position -1 0.5 3 1
light 0 spot_direction 0 -0.5 -3
light 0 spot_cutoff 50
light 0 spot_exponent 3
light 0 diffuse 1 0.7 0.4 1
enable light1
light 1 position 1.2 0 2 1
light 1 spot_direction 0 0 -1
light 1 spot_cutoff 50
light 1 spot_exponent 40
light 1 diffuse 0.4 0.8 1 1
enable light2
light 2 position 0 2 1 1
light 2 spot_direction 0 -1 0
light 2 spot_cutoff 180
light 2 spot_exponent 20
light 2 diffuse 0.2 0.2 0.2 1
material front diffuse 0.9 0.9 0.9 1
''' + grid(-3, 3, -2.2, 2.2, 40, 30) + '''
''')

S('10-attenuation-constant', '''
# covers: light constant_attenuation (k0 = 2.5 on light0, which also attenuates its ambient),
#         and a positional light1 with k0 = 0.5 (brightened, clamped where the sum passes 1).
''' + PERSP + '''
enable lighting
light_model ambient 0 0 0 1
enable light0
light 0 position -2 1 2 1
light 0 ambient 0.6 0.6 0.6 1
light 0 diffuse 1 1 1 1
light 0 constant_attenuation 2.5
enable light1
light 1 position 2 -1 3 1
light 1 diffuse 0.5 0.3 0.1 1
light 1 constant_attenuation 0.5
material front ambient 0.5 0.4 0.3 1
material front diffuse 0.7 0.8 0.9 1
push
translate -1.1 0 0
sphere 1 40 20
pop
push
translate 1.1 0 0
sphere 1 40 20
pop
''')

S('11-attenuation-distance', '''
# covers: light linear_attenuation and quadratic_attenuation (1 / (k0 + k1 d + k2 d^2)) of
#         positional lights over a tessellated plane; the attenuated specular term.
''' + PERSP + '''
enable lighting
light_model ambient 0.02 0.02 0.02 1
enable light0
light 0 position -1.5 0 0.6 1
light 0 diffuse 1 0.6 0.3 1
light 0 specular 0.6 0.6 0.6 1
light 0 constant_attenuation 0.2
light 0 linear_attenuation 0.9
enable light1
light 1 position 1.5 0.3 0.8 1
light 1 diffuse 0.3 0.7 1 1
light 1 specular 0 0 0 1
light 1 constant_attenuation 0.3
light 1 quadratic_attenuation 1.3
material front diffuse 0.9 0.9 0.9 1
material front specular 0.5 0.5 0.5 1
material front shininess 12
''' + grid(-3, 3, -2.2, 2.2, 36, 26) + '''
''')

S('12-material-ambient-diffuse', '''
# covers: material ambient, diffuse and ambient_and_diffuse, each for front, back and
#         front_and_back (only the front ones are seen), material alpha from diffuse.
''' + PERSP + '''
enable lighting
light_model ambient 0.4 0.4 0.4 1
enable light0
light 0 position -1 1 1 0
light 0 ambient 0.2 0.1 0.1 1
light 0 diffuse 0.7 0.7 0.7 1
material back ambient 1 1 1 1
material back diffuse 1 1 1 1
material front ambient 0.8 0.2 0.2 1
material front diffuse 0 0 0 1
push
translate -1.3 0.75 0
sphere 0.65 32 16
pop
material front ambient 0 0 0 1
material front diffuse 0.2 0.8 0.3 0.6
push
translate 1.3 0.75 0
sphere 0.65 32 16
pop
material front_and_back ambient_and_diffuse 0.3 0.4 0.9 1
push
translate -1.3 -0.75 0
sphere 0.65 32 16
pop
material front ambient_and_diffuse 0.9 0.7 0.2 1
material front_and_back diffuse 0.6 0.35 0.8 1
push
translate 1.3 -0.75 0
sphere 0.65 32 16
pop
''')

S('13-material-emission-specular', '''
# covers: material emission (added unlit), coloured material specular with a coloured light
#         specular, shininess 16; emission with every light off on the last object.
''' + PERSP + '''
enable lighting
enable light0
light 0 position 1 1 1 0
light 0 diffuse 0.6 0.6 0.6 1
light 0 specular 0.4 0.8 1 1
material front emission 0.25 0.05 0.15 1
material front diffuse 0.4 0.4 0.4 1
material front specular 1 0.6 0.2 1
material front shininess 16
push
translate -1 0.4 0
rotate -40 1 0 0
torus 0.35 0.8 24 40
pop
push
translate 1.2 0.3 0
sphere 0.8 40 20
pop
disable light0
material front emission 0.15 0.6 0.35 1
push
translate 0 -1.2 0
rotate 25 1 1 0
cube 0.8
pop
''')

S('14-shininess-range', '''
# covers: material shininess at the ends of its range: 0 (specular = s_m * s_l wherever n.L > 0),
#         1, 64 and 128 (the tightest highlight).
''' + PERSP + '''
enable lighting
enable light0
light 0 position 0.6 0.8 1.5 0
material front diffuse 0.3 0.2 0.4 1
material front specular 0.4 0.4 0.35 1
material front shininess 0
push
translate -1.35 0.75 0
sphere 0.65 40 20
pop
material front specular 0.8 0.8 0.8 1
material front shininess 1
push
translate 1.35 0.75 0
sphere 0.65 40 20
pop
material front shininess 64
push
translate -1.35 -0.75 0
sphere 0.65 40 20
pop
material front shininess 128
push
translate 1.35 -0.75 0
sphere 0.65 40 20
pop
''')

TWO = PERSP + '''
enable lighting
enable light0
light 0 position 0.3 0.5 1 0
light 0 specular 0.8 0.8 0.8 1
enable light1
light 1 position -2 1 -2 1
light 1 diffuse 0.6 0.4 0.2 1
material front ambient_and_diffuse 0.9 0.5 0.2 1
material back ambient_and_diffuse 0.2 0.5 0.9 1
material back specular 0.9 0.9 0.9 1
material back shininess 20
material back emission 0.05 0.1 0.05 1
push
translate -1.2 0 0
rotate 20 1 0 0
rotate 30 0 1 0
''' + halfpipe(0.9, 2.2, 24, True) + '''
pop
push
translate 1.2 0 0
rotate -20 1 0 0
rotate -30 0 1 0
''' + halfpipe(0.9, 2.2, 24, False) + '''
pop
'''

S('15-two-side', '''
# covers: light_model two_side 1: back faces (the inside of the left half-pipe) lit with the back
#         material (ambient_and_diffuse, specular, shininess, emission) and the negated normal;
#         front faces (the outside of the right one) with the front material.
light_model two_side 1
''' + TWO)

S('16-two-side-off', '''
# covers: light_model two_side 0 (the default): back faces use the front material and the normal
#         as given (so the inside of the left half-pipe is lit as if from behind).
light_model two_side 0
''' + TWO)

S('17-color-material-default', '''
# covers: color_material with GL's default (front_and_back ambient_and_diffuse): per-vertex colours
#         inside begin/end replace material ambient and diffuse; colour set before enable is taken.
''' + PERSP + '''
enable lighting
enable light0
light 0 position -0.5 0.5 1 0
light 0 specular 1 1 1 1
material front specular 0.5 0.5 0.5 1
material front shininess 30
color 0.2 0.8 0.4
enable color_material
push
translate 1.5 0.6 0
sphere 0.7 32 16
pop
push
translate -0.6 0 0
rotate -60 1 0 0
''' + grid(-1.6, 1.6, -1.6, 1.6, 12, 12, colorf=lambda x, y: (0.55 + 0.25 * math.sin(2 * x), 0.45 + 0.3 * math.cos(1.7 * y), 0.6 + 0.2 * math.sin(x * y), 1)) + '''
pop
''')

S('18-color-material-modes', '''
# covers: color_material modes diffuse, ambient, specular and emission (front_and_back), each on
#         its own sphere with the current colour; the material is reset explicitly between them.
''' + PERSP + '''
enable lighting
light_model ambient 0.6 0.6 0.6 1
enable light0
light 0 position 0.5 0.7 1 0
light 0 specular 1 1 1 1
material front_and_back ambient 0.2 0.2 0.2 1
material front_and_back diffuse 0.4 0.4 0.4 1
material front_and_back specular 0.2 0.2 0.2 1
material front_and_back shininess 20
color_material front_and_back diffuse
enable color_material
color 0.95 0.2 0.1
push
translate -1.35 0.75 0
sphere 0.65 32 16
pop
disable color_material
material front_and_back diffuse 0.4 0.4 0.4 1
color_material front_and_back ambient
enable color_material
color 0.15 0.75 0.3
push
translate 1.35 0.75 0
sphere 0.65 32 16
pop
disable color_material
material front_and_back ambient 0.2 0.2 0.2 1
color_material front_and_back specular
enable color_material
color 0.2 0.4 1
push
translate -1.35 -0.75 0
sphere 0.65 32 16
pop
disable color_material
material front_and_back specular 0.2 0.2 0.2 1
color_material front_and_back emission
enable color_material
color 0.35 0.15 0.05
push
translate 1.35 -0.75 0
sphere 0.65 32 16
pop
''')

S('19-color-material-faces', '''
# covers: color_material front ambient_and_diffuse with two-sided lighting (the back material stays
#         fixed) and color_material back diffuse with the colour set outside begin/end (the front
#         keeps its material); per-primitive colour changes between primitives.
light_model two_side 1
''' + PERSP + '''
enable lighting
enable light0
light 0 position 0.3 0.5 1 0
material front_and_back ambient_and_diffuse 0.5 0.5 0.5 1
color_material front ambient_and_diffuse
enable color_material
color 0.9 0.3 0.2
push
translate -1.2 0 0
rotate 60 0 1 0
''' + halfpipe(0.9, 2.2, 24, True) + '''
pop
disable color_material
color_material back diffuse
color 0.3 0.4 1
enable color_material
push
translate 1.2 0 0
rotate -60 0 1 0
''' + halfpipe(0.9, 2.2, 24, True) + '''
pop
''')

ORTHO_PRIM = '''size 200 150
matrix_mode projection
ortho -4.013 4.021 -3.017 2.993 -5 5
matrix_mode modelview
'''
import random
def prim_block(mode, pts, colf, normals=None):
    out = ['begin ' + mode]
    for k, p in enumerate(pts):
        out.append('color ' + V(*colf(k, p)))
        if normals: out.append('normal ' + V(*normals(k, p)))
        out.append('vertex ' + V(*p))
    out.append('end')
    return '\n'.join(out)

def prim_set(colf, normals=None):
    """One of each primitive type, in a 3 x 2 layout of cells 2.6 x 2.8 wide."""
    b = []
    # triangles: two independent triangles, top-left cell
    b.append(prim_block('triangles', [(-3.8, 0.2, 0), (-2.6, 0.25, 0), (-3.3, 2.7, 0),
                                       (-2.5, 0.4, 0), (-1.45, 1.3, 0), (-2.4, 2.8, 0)], colf, normals))
    # triangle strip, top-middle
    pts = []
    for i in range(5):
        x = -1.15 + 0.55 * i
        pts += [(x, 2.7 - 0.15 * i, 0), (x + 0.1, 0.3 + 0.1 * (i % 2), 0)]
    b.append(prim_block('triangle_strip', pts, colf, normals))
    # triangle fan, top-right
    pts = [(2.6, 1.2, 0)] + [(2.6 + 1.25 * math.cos(a), 1.2 + 1.3 * math.sin(a), 0)
                             for a in [math.radians(d) for d in range(-20, 300, 50)]]
    b.append(prim_block('triangle_fan', pts, colf, normals))
    # quads, bottom-left: two quads
    b.append(prim_block('quads', [(-3.8, -2.8, 0), (-2.7, -2.6, 0), (-2.6, -1.5, 0), (-3.7, -1.4, 0),
                                   (-2.5, -1.2, 0), (-1.4, -1.5, 0), (-1.3, -0.3, 0), (-2.6, -0.2, 0)],
                        colf, normals))
    # quad strip, bottom-middle
    pts = []
    for i in range(4):
        x = -1.1 + 0.75 * i
        pts += [(x, -2.8 + 0.1 * i, 0), (x + 0.05, -0.3 - 0.12 * i, 0)]
    b.append(prim_block('quad_strip', pts, colf, normals))
    # polygon (convex heptagon), bottom-right
    pts = [(2.6 + 1.3 * math.cos(a), -1.5 + 1.25 * math.sin(a), 0)
           for a in [math.radians(10 + d * 360 / 7) for d in range(7)]]
    b.append(prim_block('polygon', pts, colf, normals))
    return '\n'.join(b)

random.seed(4)
PAL = [(0.95, 0.25, 0.15), (0.2, 0.85, 0.3), (0.25, 0.35, 0.95), (0.9, 0.85, 0.2), (0.85, 0.3, 0.8),
       (0.2, 0.8, 0.85), (0.6, 0.6, 0.6), (0.98, 0.6, 0.25), (0.35, 0.2, 0.55), (0.15, 0.45, 0.2)]
S('20-flat-primitives', '''
# covers: shade_model flat with every primitive type (triangles, triangle_strip, triangle_fan,
#         quads, quad_strip, polygon) and a distinct colour at each vertex: GL's provoking vertex
#         (the last of each triangle, the 4th of each quad, vertex 2i+3 of quad-strip quad i counted from 0, the first of
#         a polygon); lighting off; ortho projection.
''' + ORTHO_PRIM + '''
shade_model flat
''' + prim_set(lambda k, p: PAL[k % len(PAL)]))

def affine_col(k, p):
    x, y = p[0], p[1]
    return (0.52 + 0.11 * x, 0.46 + 0.13 * y, 0.62 - 0.05 * x - 0.06 * y)
S('21-smooth-primitives', '''
# covers: shade_model smooth with every primitive type, lighting off, ortho: Gouraud interpolation
#         and the fill rule on shared edges. Colours are an affine function of position, so the
#         result does not depend on the diagonal a driver splits quads along.
''' + ORTHO_PRIM + prim_set(affine_col))

S('22-quad-diagonal', '''
# covers: smooth quads and quad strips with colours that are NOT affine, lit and unlit: the split
#         diagonal shows (GL leaves it to the implementation; lux splits (a,b,c),(a,c,d) as llvmpipe
#         does, softpipe splits along the other diagonal, so this scene holds lux to llvmpipe).
''' + ORTHO_PRIM + '''
begin quads
color 1 0.1 0.1
vertex -3.8 0.2 0
color 0.05 0.05 0.1
vertex -0.4 0.3 0
color 0.1 0.9 0.2
vertex -0.3 2.8 0
color 0.05 0.1 0.05
vertex -3.7 2.7 0
end
begin quad_strip
color 0.9 0.9 0.1
vertex 0.2 2.8 0
color 0.1 0.1 0.1
vertex 0.3 0.3 0
color 0.1 0.1 0.1
vertex 1.9 2.7 0
color 0.2 0.3 1
vertex 2 0.2 0
color 0.8 0.2 0.8
vertex 3.8 2.8 0
color 0.05 0.05 0.05
vertex 3.7 0.3 0
end
enable lighting
enable light0
light 0 position 0 0 1 1
light 0 specular 1 1 1 1
material front specular 0.7 0.7 0.7 1
material front shininess 10
begin quads
normal 0 0 1
vertex -3.8 -2.8 0
normal 0.7 0 0.7
vertex -0.3 -2.7 0
normal 0 0.7 0.7
vertex -0.4 -0.2 0
normal -0.6 -0.6 0.5
vertex -3.7 -0.3 0
end
begin quad_strip
normal 0 0 1
vertex 0.2 -0.2 0
normal 0.6 0 0.8
vertex 0.3 -2.8 0
normal -0.6 0.3 0.74
vertex 2 -0.3 0
normal 0 0 1
vertex 1.9 -2.7 0
normal 0.5 0.5 0.7
vertex 3.8 -0.2 0
normal -0.2 -0.7 0.7
vertex 3.7 -2.7 0
end
''')

S('23-flat-lit', '''
# covers: shade_model flat with lighting: each face takes the colour lit at its provoking vertex
#         (normals differ per vertex), on a sphere, a torus and a lit triangle fan.
''' + PERSP + '''
shade_model flat
enable lighting
enable light0
light 0 position -1 1 1 0
light 0 specular 1 1 1 1
material front diffuse 0.3 0.6 0.9 1
material front specular 0.6 0.6 0.6 1
material front shininess 12
push
translate -1.4 0.5 0
sphere 0.9 16 10
pop
push
translate 1.3 0.5 0
rotate -50 1 0 0
torus 0.3 0.75 10 18
pop
push
translate 0 -1.3 0.5
''' + prim_block('triangle_fan', [(0, 0, 0)] + [(1.1 * math.cos(math.radians(a)), 0.6 * math.sin(math.radians(a)), 0) for a in range(0, 361, 30)], lambda k, p: (1, 1, 1), lambda k, p: (0.6 * math.cos(k), 0.6 * math.sin(k * 1.3), 0.75)) + '''
pop
''')

LIT1 = '''enable lighting
enable light0
light 0 position -0.6 0.8 1 0
light 0 specular 1 1 1 1
material front diffuse 0.75 0.55 0.35 1
material front specular 0.6 0.6 0.6 1
material front shininess 25
'''
S('24-normalize-nonuniform', '''
# covers: enable normalize under a non-uniform scale (2, 0.6, 1): normals go through the inverse
#         transpose and are renormalised; the same ellipsoid without normalize beside it (the
#         normals come out too long or short, the lighting too bright or dark, clamped).
''' + PERSP + LIT1 + '''
push
translate -1.3 0 0
scale 0.6 1.7 1
enable normalize
sphere 0.8 40 20
pop
disable normalize
push
translate 1.3 0 0
scale 0.6 1.7 1
sphere 0.8 40 20
pop
''')

S('25-rescale-normal', '''
# covers: enable rescale_normal under a uniform scale 0.45 (the normals come out unit length,
#         as with normalize), and under a non-uniform scale (rescaled by GL's factor from the
#         inverse matrix's third row only, so not unit length); a uniform scale with neither.
''' + PERSP + LIT1 + '''
enable rescale_normal
push
translate -1.6 0.6 0
scale 0.45 0.45 0.45
sphere 1.6 40 20
pop
push
translate 1.6 0.6 0
scale 1.8 0.8 0.5
sphere 0.6 40 20
pop
disable rescale_normal
push
translate 0 -1 0
scale 0.45 0.45 0.45
sphere 1.6 40 20
pop
''')

S('26-unnormalized-normals', '''
# covers: normals given with a length other than 1 and neither normalize nor rescale_normal
#         (GL uses them as given: brighter with length 1.6, darker with 0.5), then normalize on
#         the same geometry.
''' + PERSP + LIT1 + '''
push
translate -1.95 0 0
''' + grid(-0.85, 0.85, -1.6, 1.6, 8, 12, normal=(0.3, 0.4, 1.5)) + '''
pop
push
''' + grid(-0.85, 0.85, -1.6, 1.6, 8, 12, normal=(-0.2, 0.1, 0.5)) + '''
pop
enable normalize
push
translate 1.95 0 0
''' + grid(-0.85, 0.85, -1.6, 1.6, 8, 12, normal=(0.3, 0.4, 1.5)) + '''
pop
''')

S('27-cull-face', '''
# covers: enable cull_face with cull_face back (the default), front and front_and_back, and
#         front_face cw: which of the faces of spheres and tori disappear (seen through the holes).
''' + PERSP + LIT1 + '''
light_model two_side 1
material back diffuse 0.2 0.7 0.4 1
enable cull_face
push
translate -1.5 0.7 0
rotate 70 1 0 0
sphere 0.75 24 12
pop
cull_face front
push
translate 0 0.7 0
rotate 70 1 0 0
sphere 0.75 24 12
pop
front_face cw
push
translate 1.5 0.7 0
rotate 70 1 0 0
sphere 0.75 24 12
pop
cull_face back
push
translate -0.9 -0.9 0
rotate -60 1 0 0
torus 0.3 0.7 16 32
pop
cull_face front_and_back
push
translate 1.2 -0.9 0
sphere 0.7 24 12
pop
''')

S('28-front-face-cw', '''
# covers: front_face cw with two-sided lighting and no culling: the faces GL calls front and back
#         swap, so the outside of a sphere gets the back material with the negated normal; and a
#         triangle strip wound clockwise drawn under front_face ccw; light1 shines from behind,
#         so only the negated normals catch it.
''' + PERSP + LIT1 + '''
light_model two_side 1
enable light1
light 1 position 0.3 -0.2 -1 0
light 1 diffuse 0.9 0.8 0.7 1
material back diffuse 0.25 0.55 0.9 1
front_face cw
push
translate -1.2 0 0
sphere 1 32 16
pop
front_face ccw
push
translate 1.3 0 0
''' + grid(1, -1, -1.4, 1.4, 6, 8) + '''
pop
''')

S('29-eight-lights', '''
# covers: all 8 lights at once: directional, positional and spot lights of different colours with
#         ambient, diffuse and specular terms, attenuation on some; sum clamped per channel.
''' + PERSP + '''
enable lighting
light_model ambient 0.05 0.05 0.05 1
material front diffuse 0.7 0.7 0.7 1
material front specular 0.5 0.5 0.5 1
material front shininess 30
enable light0
light 0 position 1 0 0.3 0
light 0 diffuse 0.45 0 0 1
light 0 specular 0.3 0.3 0.3 1
enable light1
light 1 position -1 0 0.3 0
light 1 diffuse 0 0.35 0 1
enable light2
light 2 position 0 1 0.3 0
light 2 diffuse 0 0 0.5 1
light 2 specular 0.4 0.4 0.4 1
enable light3
light 3 position 0 -1 0.3 0
light 3 diffuse 0.3 0.3 0 1
enable light4
light 4 position 2 2 2 1
light 4 diffuse 0.2 0.1 0.3 1
light 4 ambient 0.05 0.02 0.02 1
light 4 linear_attenuation 0.2
enable light5
light 5 position -2 -2 2 1
light 5 diffuse 0.1 0.3 0.3 1
light 5 specular 0.5 0.4 0.3 1
enable light6
light 6 position 0 0 4 1
light 6 spot_direction 0 0 -1
light 6 spot_cutoff 12
light 6 spot_exponent 4
light 6 diffuse 0.4 0.4 0.4 1
enable light7
light 7 position -3 2 1 1
light 7 diffuse 0.25 0.15 0.05 1
light 7 quadratic_attenuation 0.05
push
translate -0.9 0 0
sphere 1.1 48 24
pop
push
translate 1.6 0 0
rotate 50 1 0 0
torus 0.25 0.6 20 32
pop
''')

S('30-colored-lights', '''
# covers: coloured lights on coloured materials (component-wise products, the course notes'
#         examples): white light on a red object is red; red light on white is red; red light on
#         green is dark; a cyan light on a magenta object leaves only blue.
''' + PERSP + '''
enable lighting
light_model ambient 0 0 0 1
enable light0
light 0 position 0 0 1 0
light 0 diffuse 1 1 1 1
material front diffuse 0.9 0.15 0.1 1
push
translate -1.6 0.75 0
sphere 0.7 32 16
pop
light 0 diffuse 0.95 0.05 0.05 1
material front diffuse 1 1 1 1
push
translate 0 0.75 0
sphere 0.7 32 16
pop
material front diffuse 0.05 0.95 0.05 1
push
translate 1.6 0.75 0
sphere 0.7 32 16
pop
light 0 diffuse 0 1 1 1
material front diffuse 1 0 1 1
push
translate -0.8 -0.85 0
sphere 0.7 32 16
pop
light 0 diffuse 0.6 0.8 0.35 1
material front diffuse 0.85 0.4 0.95 1
push
translate 0.8 -0.85 0
sphere 0.7 32 16
pop
''')

S('31-ortho', '''
# covers: ortho projection (glOrtho) with a non-square aspect, lit shapes under rotation,
#         depth test in orthographic depth.
size 200 120
matrix_mode projection
ortho -3.3 3.3 -2 2 -10 10
matrix_mode modelview
enable depth_test
''' + LIT1 + '''
rotate 20 1 0 0
push
translate -2 0 0
rotate 30 0 1 0
cube 1.6
pop
push
rotate 60 1 0 0
torus 0.3 0.8 20 36
pop
push
translate 2 0 0
sphere 0.9 32 16
pop
''')

S('32-frustum', '''
# covers: frustum (glFrustum) with an off-centre, asymmetric window; perspective depth; lit
#         cone, cylinder and cube from the shape library.
size 160 120
matrix_mode projection
frustum -0.3 0.5 -0.25 0.35 1 20
matrix_mode modelview
translate 0 0 -6
enable depth_test
''' + LIT1 + '''
push
translate -1.3 -0.6 0
rotate -90 1 0 0
cone 0.8 1.8 24 6
pop
push
translate 0.9 -0.8 -0.5
rotate -70 1 0 0
rotate 10 0 1 0
cylinder 0.6 1.8 24 4
pop
push
translate 0.3 1 -1
rotate 40 1 1 0
cube 1
pop
''')

S('33-perspective-near', '''
# covers: large triangles close to the eye under a wide perspective: colours interpolated
#         perspective-correct across a floor that runs from in front of the eye to far away
#         (affine interpolation would bend the bands); unlit vertex colours.
size 160 120
matrix_mode projection
perspective 70 1.333333 0.1 60
matrix_mode modelview
lookat 0 1 0 0 0.4 -4 0 1 0
enable depth_test
begin triangles
color 1 0.05 0.05
vertex -3 0 0.5
color 0.05 0.05 1
vertex 3 0 0.5
color 0.05 1 0.1
vertex 0 0 -40
end
begin triangles
color 0.9 0.9 0.1
vertex -3 0 0.5
color 0.1 0.9 0.9
vertex 0 0 -40
color 0.9 0.1 0.9
vertex -30 0 -40
end
begin triangles
color 0.2 0.9 0.3
vertex 1.2 3 -2
color 0.9 0.2 0.4
vertex 1.2 0.05 -2
color 0.2 0.2 0.9
vertex 1.2 3 -30
end
''')

S('34-perspective-lit-floor', '''
# covers: a lit floor of a few large quads near the eye (lighting per vertex, interpolated
#         perspective-correct), a positional light with local viewer, specular and linear
#         attenuation; the floor is wound clockwise seen from above (a back face, lit as a front
#         one without two-sided lighting).
size 160 120
matrix_mode projection
perspective 60 1.333333 0.2 100
matrix_mode modelview
lookat 0 1.2 2 0 0.5 -5 0 1 0
enable depth_test
enable lighting
light_model local_viewer 1
enable light0
light 0 position 0 3 -4 1
light 0 specular 1 1 1 1
light 0 linear_attenuation 0.05
material front diffuse 0.6 0.7 0.5 1
material front specular 0.5 0.5 0.5 1
material front shininess 8
''' + floor(-12, 12, 3, -45, 6, 8) + '''
''')

S('35-near-clip', '''
# covers: triangles crossing the near plane (clipped in clip space, colours of the new vertices
#         interpolated), lit and unlit, with a near plane at 1; a sphere cut by the near plane.
size 160 120
matrix_mode projection
perspective 50 1.333333 1 30
matrix_mode modelview
enable depth_test
begin triangles
color 1 0.2 0.1
vertex -2 -1 -4
color 0.1 1 0.2
vertex 2 -1.2 -4
color 0.2 0.3 1
vertex 0 -0.4 2
end
begin triangle_fan
color 0.9 0.9 0.2
vertex -1.5 1.2 -3
color 0.2 0.9 0.9
vertex -2.5 0.5 0.5
color 0.9 0.2 0.9
vertex -0.5 1.5 1
color 0.9 0.5 0.2
vertex -0.2 1 -5
end
enable lighting
enable light0
light 0 position 0.5 1 1 0
light 0 specular 1 1 1 1
material front diffuse 0.5 0.6 0.9 1
material front specular 0.6 0.6 0.6 1
material front shininess 20
push
translate 1.5 0.3 -2.3
sphere 1.4 32 16
pop
''')

S('36-obj-bunny', '''
# covers: an OBJ model (the Stanford bunny, 3674 triangles with per-vertex normals, drawn as
#         indexed arrays) with two lights and specular; many small triangles and silhouettes.
size 200 150
matrix_mode projection
perspective 35 1.333333 5 60
matrix_mode modelview
lookat 0 5 22 0 4.5 0 0 1 0
enable depth_test
enable lighting
enable light0
light 0 position -1 1 1 0
light 0 specular 1 1 1 1
enable light1
light 1 position 6 2 4 1
light 1 diffuse 0.5 0.35 0.2 1
light 1 specular 0.5 0.5 0.5 1
material front diffuse 0.7 0.72 0.8 1
material front specular 0.5 0.5 0.5 1
material front shininess 40
rotate -20 0 1 0
obj ../../examples/scenes/bunny.obj
''')

S('37-obj-wuson', '''
# covers: a real OBJ model from Debian's assimp-testmodels (WusonOBJ.obj, 3732 faces with
#         normals) by absolute path, lit by a positional and a directional light, local viewer.
size 160 120
matrix_mode projection
perspective 40 1.333333 0.5 20
matrix_mode modelview
lookat -1.2 1.2 -3.2 0 0.75 0 0 1 0
enable depth_test
enable lighting
light_model local_viewer 1
enable light0
light 0 position -0.3 1 -1 0
light 0 diffuse 0.8 0.75 0.7 1
light 0 specular 0.6 0.6 0.6 1
enable light1
light 1 position 2 1 -1 1
light 1 diffuse 0.2 0.3 0.5 1
material front_and_back diffuse 0.85 0.6 0.35 1
material front_and_back specular 0.4 0.4 0.4 1
material front_and_back shininess 20
obj /usr/share/assimp/models/OBJ/WusonOBJ.obj
''')

S('38-obj-spider-mtl', '''
# covers: an OBJ model with its MTL materials (`obj PATH mtl`: Ka, Kd, Ks, Ns of each group, front
#         and back; the spider from assimp-testmodels), two-sided lighting, the material restored
#         after the model (the sphere after it uses the scene's material).
size 160 120
matrix_mode projection
perspective 40 1.333333 20 600
matrix_mode modelview
lookat 0 140 220 -15 0 0 0 1 0
enable depth_test
enable lighting
light_model two_side 1
enable light0
light 0 position 0.5 1 0.8 0
light 0 diffuse 0.9 0.9 0.9 1
material front_and_back diffuse 0.2 0.9 0.4 1
obj /usr/share/assimp/models/OBJ/spider.obj mtl
translate 60 -20 60
sphere 20 24 12
''')

S('39-shapes', '''
# covers: the procedural shapes (teapot, cone, cylinder, torus, sphere, cube) lit with specular;
#         quad strips and fans from the shape library.
size 200 150
matrix_mode projection
perspective 40 1.333333 1 30
matrix_mode modelview
lookat 0 2 7 0 0 0 0 1 0
enable depth_test
''' + LIT1 + '''
push
translate -1.8 0.7 0
teapot 1.1 8
pop
push
translate 1.6 0.4 0
rotate -90 1 0 0
cone 0.7 1.5 24 4
pop
push
translate 0 -1.2 0.6
rotate -90 1 0 0
cylinder 0.5 0.8 24 2
pop
push
translate 0.1 1.2 -1.5
rotate 60 1 0 0
torus 0.2 0.55 16 32
pop
push
translate -1.7 -1.1 0.8
sphere 0.5 24 12
pop
push
translate 1.8 -1.2 0.6
rotate 30 1 1 1
cube 0.8
pop
''')

S('40-negative-light', '''
# covers: a light with negative colours (the course notes: shadows by subtracting light): a second
#         light subtracts diffuse and ambient, the sum is clamped at 0 per channel only at the end.
''' + PERSP + '''
enable lighting
enable light0
light 0 position 0 0.3 1 0
light 0 diffuse 1 0.95 0.9 1
enable light1
light 1 position 1.5 -0.5 1.5 1
light 1 diffuse -0.8 -0.4 -0.2 1
light 1 ambient -0.1 0 0 1
material front diffuse 0.9 0.85 0.8 1
''' + grid(-3, 3, -2.2, 2.2, 30, 22) + '''
''')

S('41-clamp', '''
# covers: colours over 1 clamped per channel before interpolation: three lights whose sum passes 1
#         in some channels, a bright emission, a large specular.
''' + PERSP + '''
enable lighting
light_model ambient 0.25 0.25 0.25 1
enable light0
light 0 position -1 0.5 1 0
light 0 diffuse 1.4 0.6 0.3 1
enable light1
light 1 position 1 0.5 1 0
light 1 diffuse 0.3 1.2 0.5 1
light 1 specular 2 2 2 1
enable light2
light 2 position 0 -1 1 0
light 2 diffuse 0.2 0.3 1.5 1
material front ambient 0.6 0.5 0.4 1
material front diffuse 0.8 0.8 0.8 1
material front specular 0.5 0.5 0.5 1
material front shininess 8
sphere 1.4 48 24
push
translate 2.2 1.2 0
material front emission 0.9 0.2 0.1 1
sphere 0.5 24 12
pop
''')

S('42-homogeneous-vertex', '''
# covers: vertex X Y Z W with W other than 1 (the point x/w, y/w, z/w; colours still interpolate
#         perspective-correct in clip space), unlit, under perspective.
''' + PERSP + '''
begin triangles
color 1 0.2 0.1
vertex -2.4 -1.6 0 1
color 0.1 0.9 0.2
vertex -0.4 -1.6 0 2
color 0.2 0.2 1
vertex -1.8 1.8 0 1
end
begin triangle_strip
color 0.9 0.9 0.1
vertex 0.2 1.5 0 0.8
color 0.8 0.1 0.8
vertex 0.2 -0.9 0 0.5
color 0.1 0.8 0.8
vertex 2.5 1.5 -1 1
color 0.9 0.4 0.1
vertex 2.5 -1.5 -1 1.5
end
''')

S('43-clear-and-stacks', '''
# covers: clear_color and clear in the middle of a frame (the triangle drawn before is erased),
#         push/pop of the projection and modelview stacks, identity, translate/rotate/scale order.
size 160 120
clear_color 0.15 0.2 0.35
begin triangles
color 1 1 1
vertex -1 -1 0
vertex 1 -1 0
vertex 0 1 0
end
clear
matrix_mode projection
push
perspective 40 1.333333 1 30
matrix_mode modelview
push
translate 0 0 -6
push
rotate 30 0 0 1
translate 1 0 0
scale 1 0.5 1
begin quads
color 0.9 0.3 0.2
vertex -1 -1 0
color 0.9 0.3 0.2
vertex 1 -1 0
color 0.9 0.3 0.2
vertex 1 1 0
color 0.9 0.3 0.2
vertex -1 1 0
end
pop
translate -1.5 0.5 0
scale 0.5 0.5 0.5
begin triangles
color 0.2 0.9 0.4
vertex -1 -1 0
vertex 1 -1 0
vertex 0 1 0
end
pop
matrix_mode projection
pop
matrix_mode modelview
identity
ortho -4 4 -3 3 -1 1
begin triangles
color 0.9 0.8 0.2
vertex 2 -2.8 0
vertex 3.8 -2.8 0
vertex 3 -1.5 0
end
''')

S('44-color-material-back-begin-end', '''
# covers: color_material back diffuse with two-sided lighting and the colour changing inside
#         begin/end (per vertex), on back faces lit from behind. MESA 22.3 GETS THIS WRONG, so this
#         scene is compared with hand-computed values instead of Mesa (see run.sh):
#   light0 directional from -z (position 0 0 -1 0), diffuse 1, specular 0; global ambient 0.2;
#   back ambient 0.2, back diffuse = the current colour; the strip is wound clockwise (back faces)
#   with normal (0,0,1), negated for back faces to (0,0,-1), so n.L = 1 and
#   colour = 0.2 * 0.2 + 1 * c = 0.04 + c per channel. With c = (0.6, 0.2, 0.4) at every vertex of
#   the left strip: (0.64, 0.24, 0.44) -> round(x 255) = (163, 61, 112), flat over the strip.
#   The right strip has c = (0.6, 0.2, 0.4) at its left vertices (x = 0.5) and (0.2, 0.6, 0.3) at
#   its right ones (x = 3.5): colour = (0.64 - 0.4 t, 0.24 + 0.4 t, 0.44 - 0.1 t), t = (x - 0.5) / 3.
#   Pixel centres of row 75 (y = -0.04) and the expected bytes (run.sh checks them within 1):
#     pixel 50  (x = -1.9844): (163.2, 61.2, 112.2)  -> 163 61 112
#     pixel 120 (x =  0.8275): (152.07, 72.33, 109.42) -> 152 72 109
#     pixel 150 (x =  2.0326): (111.09, 113.31, 99.17) -> 111 113 99
#     pixel 180 (x =  3.2377): (70.12, 154.28, 88.93) -> 70 154 89
#   Mesa 22.3 gets red right and green and blue wrong, differently per driver: softpipe gives
#   (163, 20, 20) at pixel 50, llvmpipe (163, 255, 255). The same scene with color_material
#   front_and_back (equivalent here: every face is a back face), in equivalent/, Mesa renders
#   correctly, and that is the reference lux is compared with for this scene.
# probe: 50,75=163,61,112
# probe: 120,75=152,72,109
# probe: 150,75=111,113,99
# probe: 180,75=70,154,89
''' + ORTHO_PRIM + '''
enable lighting
light_model two_side 1
enable light0
light 0 position 0 0 -1 0
light 0 specular 0 0 0 1
material front_and_back ambient 0.2 0.2 0.2 1
material front_and_back diffuse 0.8 0.8 0.8 1
color_material back diffuse
enable color_material
begin triangle_strip
color 0.6 0.2 0.4
normal 0 0 1
vertex -3.5 2 0
color 0.6 0.2 0.4
vertex -0.5 2 0
color 0.6 0.2 0.4
vertex -3.5 -2 0
color 0.6 0.2 0.4
vertex -0.5 -2 0
end
begin triangle_strip
color 0.6 0.2 0.4
normal 0 0 1
vertex 0.5 2 0
color 0.2 0.6 0.3
vertex 3.5 2 0
color 0.6 0.2 0.4
vertex 0.5 -2 0
color 0.2 0.6 0.3
vertex 3.5 -2 0
end
''')

os.makedirs(os.path.join(OUT, 'equivalent'), exist_ok=True)
eq = scenes['44-color-material-back-begin-end'].replace('color_material back diffuse\n', 'color_material front_and_back diffuse\n')
eq = '# The Mesa reference for ../44-color-material-back-begin-end.scene: the same scene with\n# color_material front_and_back, which Mesa renders correctly (every face drawn is a back face,\n# so tracking the front too changes nothing). Generated from it; do not edit by hand.\n' + eq
with open(os.path.join(OUT, 'equivalent', '44-color-material-back-begin-end.scene'), 'w') as f:
    f.write(eq)
for name, text in scenes.items():
    with open(os.path.join(OUT, name + '.scene'), 'w') as f:
        f.write(text)
print(len(scenes), 'scenes')
