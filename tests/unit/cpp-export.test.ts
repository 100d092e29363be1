// The keys for the lecture's C++ program: the export compiles with g++ against a small vecmath-like header,
// and with a correct UpdateModelMat (written here, in the slides' sample-program style) the exported output
// function writes what the app's reference computes, within the homework check's tolerance, and the app's
// check (outputParser, diagnoseHomework) reads it as a match.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat4 } from 'gl-matrix';
import { ReferenceTrack } from '../../web/core/ReferenceTrack';
import type { Track } from '../../web/core/types';
import {
  cppKeyframes, cppOutputFunction, DEFAULT_OUTPUT_STEP, floatDecimal, floatLiteral, outputSampleCount, outputStepProblem, plainKeys, rotationRows,
} from '../../web/homework/cppExport';
import { diagnoseHomework, sceneSize } from '../../web/homework/diagnoseHomework';
import { parseHomeworkOutput } from '../../web/homework/outputParser';
import { defaultDocument } from '../../web/state/document/StudioDocument';

const folder = mkdtempSync(join(tmpdir(), 'kf-cpp-export-'));
afterAll(() => rmSync(folder, { recursive: true, force: true }));

/** Just enough of vecmath (Point3f, Vector3f, Matrix3f with the row-major 9-float constructor, Quat4f) for the sample program's code. */
const VECMATH_H = String.raw`
#pragma once
#include <cmath>
struct Tuple3f {
    float x, y, z;
    Tuple3f( float x = 0, float y = 0, float z = 0 ) : x( x ), y( y ), z( z ) {}
    void negate() { x = -x; y = -y; z = -z; }
};
struct Vector3f : Tuple3f { using Tuple3f::Tuple3f; Vector3f( const Tuple3f & t ) : Tuple3f( t ) {} };
struct Point3f : Tuple3f { using Tuple3f::Tuple3f; Point3f( const Tuple3f & t ) : Tuple3f( t ) {} };
inline Tuple3f operator+( const Tuple3f & a, const Tuple3f & b ) { return Tuple3f( a.x + b.x, a.y + b.y, a.z + b.z ); }
inline Tuple3f operator-( const Tuple3f & a, const Tuple3f & b ) { return Tuple3f( a.x - b.x, a.y - b.y, a.z - b.z ); }
inline Tuple3f operator*( float s, const Tuple3f & a ) { return Tuple3f( s * a.x, s * a.y, s * a.z ); }
struct Matrix3f {
    float m00, m01, m02, m10, m11, m12, m20, m21, m22;
    Matrix3f() : Matrix3f( 1, 0, 0, 0, 1, 0, 0, 0, 1 ) {}
    Matrix3f( float a00, float a01, float a02, float a10, float a11, float a12, float a20, float a21, float a22 )
        : m00( a00 ), m01( a01 ), m02( a02 ), m10( a10 ), m11( a11 ), m12( a12 ), m20( a20 ), m21( a21 ), m22( a22 ) {}
    void getColumn( int c, Vector3f * v ) const {
        if ( c == 0 ) *v = Vector3f( m00, m10, m20 );
        else if ( c == 1 ) *v = Vector3f( m01, m11, m21 );
        else *v = Vector3f( m02, m12, m22 );
    }
};
struct Quat4f {
    float x = 0, y = 0, z = 0, w = 1;
    // The rotation matrix's quaternion (Shepperd: from the largest of w, x, y, z).
    void set( const Matrix3f & m ) {
        const float tr = m.m00 + m.m11 + m.m22;
        if ( tr > 0 ) { float s = std::sqrt( tr + 1 ) * 2; w = s / 4; x = ( m.m21 - m.m12 ) / s; y = ( m.m02 - m.m20 ) / s; z = ( m.m10 - m.m01 ) / s; }
        else if ( m.m00 > m.m11 && m.m00 > m.m22 ) { float s = std::sqrt( 1 + m.m00 - m.m11 - m.m22 ) * 2; w = ( m.m21 - m.m12 ) / s; x = s / 4; y = ( m.m01 + m.m10 ) / s; z = ( m.m02 + m.m20 ) / s; }
        else if ( m.m11 > m.m22 ) { float s = std::sqrt( 1 + m.m11 - m.m00 - m.m22 ) * 2; w = ( m.m02 - m.m20 ) / s; x = ( m.m01 + m.m10 ) / s; y = s / 4; z = ( m.m12 + m.m21 ) / s; }
        else { float s = std::sqrt( 1 + m.m22 - m.m00 - m.m11 ) * 2; w = ( m.m10 - m.m01 ) / s; x = ( m.m02 + m.m20 ) / s; y = ( m.m12 + m.m21 ) / s; z = s / 4; }
    }
};
`;

/** The sample program around the export: its Keyframe, its keyframes, a correct UpdateModelMat (Hermite + slerp). */
const PROGRAM_HEAD = String.raw`
#include <cmath>
#include <cstdio>
#include <vector>
#include "vecmath.h"
using namespace std;

struct Keyframe
{
    float    time; // 時刻
    Point3f  pos;  // 位置
    Matrix3f ori;  // 向き
};
vector< Keyframe > keyframes;
`;

const UPDATE_MODEL_MAT = String.raw`
enum TangentEnum { T_CATMULL_ROM, T_SAMPLE_CODE_AXIS };
TangentEnum tangent_mode = TANGENT_MODE;

// Catmull-Rom velocity at key i (per unit time; one-sided at the two ends).
Vector3f CatmullRom( int i )
{
    const int n = (int) keyframes.size();
    const int a = ( i == 0 ) ? 0 : i - 1;
    const int b = ( i == n - 1 ) ? n - 1 : i + 1;
    return ( 1.0f / ( keyframes[ b ].time - keyframes[ a ].time ) ) * ( keyframes[ b ].pos - keyframes[ a ].pos );
}

void UpdateModelMat( float time, float mat[ 16 ] )
{
    // 区間番号と区間内でのローカル時刻(0.0 ~ 1.0)を計算
    const int n = (int) keyframes.size();
    int seg_no; float t;
    if ( n == 1 || time < keyframes[ 0 ].time ) { seg_no = 0; t = 0.0f; }
    else if ( time >= keyframes[ n - 1 ].time ) { seg_no = n - 2; t = 1.0f; }
    else
    {
        for ( seg_no = 0; seg_no < n - 2; seg_no++ )
            if ( time < keyframes[ seg_no + 1 ].time ) break;
        t = ( time - keyframes[ seg_no ].time ) / ( keyframes[ seg_no + 1 ].time - keyframes[ seg_no ].time );
    }
    const int next = ( n == 1 ) ? 0 : seg_no + 1;

    // 位置を計算 (エルミート補間)
    const Point3f & p0 = keyframes[ seg_no ].pos;
    const Point3f & p1 = keyframes[ next ].pos;
    Vector3f v0, v1;
    if ( tangent_mode == T_SAMPLE_CODE_AXIS )
    {
        keyframes[ seg_no ].ori.getColumn( 2, &v0 );
        keyframes[ next ].ori.getColumn( 2, &v1 );
        v0.negate();
        v1.negate();
    }
    else
    {
        const float d = ( n == 1 ) ? 0.0f : keyframes[ next ].time - keyframes[ seg_no ].time;
        v0 = d * CatmullRom( seg_no );
        v1 = d * CatmullRom( next );
    }
    Vector3f a, b, c, d;
    a = 2.0f * p0 - 2.0f * p1 + v0 + v1;
    b = -3.0f * p0 + 3.0f * p1 - 2.0f * v0 - v1;
    c = v0;
    d = p0;
    Vector3f p = t*t*t * a + t*t * b + t * c + d;

    // 向きを計算 (球面線形補間)
    Quat4f q0, q1, q;
    q0.set( keyframes[ seg_no ].ori );
    q1.set( keyframes[ next ].ori );
    float dot = q0.x * q1.x + q0.y * q1.y + q0.z * q1.z + q0.w * q1.w;
    if ( dot < 0.0f ) { q1.x = -q1.x; q1.y = -q1.y; q1.z = -q1.z; q1.w = -q1.w; dot = -dot; }
    float w0 = 1.0f - t, w1 = t;
    if ( dot < 0.9999f )
    {
        const float theta = acosf( dot );
        w0 = sinf( ( 1.0f - t ) * theta ) / sinf( theta );
        w1 = sinf( t * theta ) / sinf( theta );
    }
    q.x = w0 * q0.x + w1 * q1.x; q.y = w0 * q0.y + w1 * q1.y; q.z = w0 * q0.z + w1 * q1.z; q.w = w0 * q0.w + w1 * q1.w;
    const float len = sqrtf( q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w );
    q.x /= len; q.y /= len; q.z /= len; q.w /= len;

    // 4x4 変換行列 (OpenGL の列・行表現: mat[ 列 * 4 + 行 ])
    const float xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
    const float xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z, wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
    mat[ 0 ] = 1 - 2 * ( yy + zz ); mat[ 4 ] = 2 * ( xy - wz );     mat[ 8 ] = 2 * ( xz + wy );      mat[ 12 ] = p.x;
    mat[ 1 ] = 2 * ( xy + wz );     mat[ 5 ] = 1 - 2 * ( xx + zz ); mat[ 9 ] = 2 * ( yz - wx );      mat[ 13 ] = p.y;
    mat[ 2 ] = 2 * ( xz - wy );     mat[ 6 ] = 2 * ( yz + wx );     mat[ 10 ] = 1 - 2 * ( xx + yy ); mat[ 14 ] = p.z;
    mat[ 3 ] = 0;                   mat[ 7 ] = 0;                   mat[ 11 ] = 0;                   mat[ 15 ] = 1;
}
`;

const MAIN = String.raw`
int main( int argc, char ** argv )
{
    SetKeyframesFromStudio();
    WriteAnimationForStudio( argv[ 1 ] );
    return 0;
}
`;

/** Compiles the exported keys and output function into the program and returns what it writes. */
function runProgram(name: string, track: Track, step: number, tangent: 'T_CATMULL_ROM' | 'T_SAMPLE_CODE_AXIS'): string {
  writeFileSync(join(folder, 'vecmath.h'), VECMATH_H);
  const source = join(folder, `${name}.cpp`);
  writeFileSync(source, [PROGRAM_HEAD, cppKeyframes(track), UPDATE_MODEL_MAT, cppOutputFunction(track, step), MAIN].join('\n'));
  const binary = join(folder, name);
  execFileSync('g++', ['-std=c++17', '-O1', '-Wall', '-Werror', `-DTANGENT_MODE=${tangent}`, '-o', binary, source], { cwd: folder, timeout: 120_000 });
  const output = join(folder, `${name}.txt`);
  execFileSync(binary, [output], { timeout: 60_000 });
  return readFileSync(output, 'utf8');
}

/** The rotation angle (degrees) between the rotation parts of two column-major 4 × 4 matrices: ‖ΔR‖_F = 2√2 sin(θ/2). */
function angleBetweenDeg(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let sum = 0;
  for (const i of [0, 1, 2, 4, 5, 6, 8, 9, 10]) sum += (a[i] - b[i]) ** 2;
  return (2 * Math.asin(Math.min(1, Math.sqrt(sum) / (2 * Math.SQRT2))) * 180) / Math.PI;
}

/** The output's lines (comments skipped) as numbers. */
function samples(text: string): number[][] {
  return text.split('\n').filter((l) => l.trim() !== '' && !l.startsWith('#')).map((l) => l.trim().split(/\s+/).map(Number));
}

/**
 * Checks the program's output against the reference: the times asked for, and every pose within 1e-4 of the scene
 * size and 0.01°; and the app's own check reads it and finds it a match.
 */
function expectMatchesReference(text: string, track: Track, step: number): void {
  const lines = samples(text);
  const keys = track.keys;
  expect(lines).toHaveLength(outputSampleCount(track, step));
  expect(lines[0][0]).toBe(Math.fround(keys[0].time));
  expect(lines[lines.length - 1][0]).toBe(Math.fround(keys[keys.length - 1].time));
  const reference = new ReferenceTrack(track);
  const pose = mat4.create();
  const size = sceneSize(track);
  let worstPosition = 0;
  let worstAngle = 0;
  lines.forEach((line, i) => {
    expect(line).toHaveLength(17);
    if (i > 0) expect(line[0]).toBeGreaterThan(lines[i - 1][0]);
    const m = line.slice(1);
    reference.sample(line[0], pose);
    worstPosition = Math.max(worstPosition, Math.hypot(m[12] - pose[12], m[13] - pose[13], m[14] - pose[14]) / size);
    worstAngle = Math.max(worstAngle, angleBetweenDeg(m, pose));
    expect([m[3], m[7], m[11], m[15]]).toEqual([0, 0, 0, 1]);
  });
  expect(worstPosition).toBeLessThan(1e-4);
  expect(worstAngle).toBeLessThan(0.01);
  const report = diagnoseHomework(track, parseHomeworkOutput(text));
  expect(report.lines).toBe(lines.length);
  expect(report.diagnosis).toEqual(['match']);
  expect(report.firstDeviationTime).toBeNull();
}

describe('C++ number literals', () => {
  it('read back as the same float, with a point or an exponent before the f', () => {
    expect(floatLiteral(1)).toBe('1.0f');
    expect(floatLiteral(-5)).toBe('-5.0f');
    expect(floatLiteral(0.1)).toBe('0.1f');
    expect(floatLiteral(1.2)).toBe('1.2f');
    expect(floatLiteral(-0)).toBe('-0.0f');
    expect(floatLiteral(1e21)).toMatch(/^1e\+21f$/);
    fc.assert(fc.property(fc.float({ noNaN: true, noDefaultInfinity: true }), (x) => {
      const text = floatDecimal(x);
      expect(text).toMatch(/[.e]/);
      expect(Math.fround(Number(text))).toBe(Math.fround(x));
      expect(text.replace(/^-/, '').replace(/e.*$/, '').replace('.', '').replace(/^0+/, '').replace(/0+$/, '').length).toBeLessThanOrEqual(9);
    }), { numRuns: 2000 });
  });

  it('a key\'s rotation matrix is its quaternion\'s, row by row (m00, m01, …, m22)', () => {
    const h = Math.SQRT1_2;
    const rows = rotationRows([], [0, 0, h, h]); // 90° about +Z: x → y
    expect(rows.map((v) => Math.round(v * 1e12) / 1e12 + 0)).toEqual([0, -1, 0, 1, 0, 0, 0, 0, 1]);
    expect(rotationRows([], [0, 0, 0, 2])).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]); // normalized first
  });
});

describe('the exported keys', () => {
  const track = defaultDocument().track;

  it('fill keyframes with each key\'s time, Point3f, Matrix3f and the quaternion in a comment', () => {
    const code = cppKeyframes(track);
    expect(code).toContain('keyframes.clear();');
    expect(code.match(/keyframes\.push_back\( key \);/g)).toHaveLength(5);
    expect(code).toContain('key.time = 1.0f;');
    expect(code).toContain('key.pos = Point3f( -5.0f, 1.2f, 2.0f );');
    expect(code).toMatch(/\/\/ key 1: quaternion \(x, y, z, w\) = \(0\.0, 0\.5, 0\.0, 0\.866025\d*\)/);
    expect(code).toContain('position: hermite (tangents: catmull-rom), orientation: slerp');
  });

  it('as plain text: one line time x y z qx qy qz qw per key, after two comment lines', () => {
    const lines = plainKeys(track).trim().split('\n');
    expect(lines).toHaveLength(7);
    expect(lines[1]).toBe('# time x y z qx qy qz qw');
    expect(lines[2].split(' ').map(Number)).toEqual([1, -5, 1.2, 2, 0, 0.5, 0, Number(floatDecimal(Math.sqrt(3) / 2))]);
  });

  it('the output step: from 1 ms, at most 200,000 lines, the last key time always the last line', () => {
    expect(outputSampleCount(track, 0.1)).toBe(41);
    expect(outputSampleCount(track, 0.3)).toBe(15); // 1, 1.3, …, 4.9, then 5
    expect(outputSampleCount({ ...track, keys: track.keys.slice(0, 1) }, 0.1)).toBe(1);
    expect(outputStepProblem(track, 0.1)).toBeNull();
    expect(outputStepProblem(track, NaN)).toBe('notANumber');
    expect(outputStepProblem(track, 0)).toBe('tooSmall');
    expect(outputStepProblem({ ...track, keys: [track.keys[0], { ...track.keys[1], time: 1e6 }] }, 0.001)).toBe('tooManySamples');
    expect(() => cppOutputFunction(track, -1)).toThrow(RangeError);
  });

  it('compile with g++, and with a correct UpdateModelMat (Hermite, Catmull-Rom, slerp) write the reference\'s poses', () => {
    const text = runProgram('catmull', track, DEFAULT_OUTPUT_STEP, 'T_CATMULL_ROM');
    expect(text.startsWith('# t m0 ... m15')).toBe(true);
    expectMatchesReference(text, track, DEFAULT_OUTPUT_STEP);
  }, 180_000);

  it('at uneven times, a negated quaternion and the sample code\'s tangents (方法2), with another step', () => {
    const keys = track.keys.map((k, i) => ({
      ...k,
      time: [0.5, 1.7, 2, 3.5, 6.25][i],
      rotation: i === 2 ? (k.rotation.map((c) => -c) as typeof k.rotation) : k.rotation,
    }));
    const uneven: Track = { ...track, keys, tangents: 'sample-code-axis' };
    const step = 0.037;
    expectMatchesReference(runProgram('axis', uneven, step, 'T_SAMPLE_CODE_AXIS'), uneven, step);
  }, 180_000);
});
