// The rig, skinned glTF, the kept source mesh and quad export (§5) through
// the Swift API, on the converted built-in creature: a rig rooted at the
// skeleton's centre has a leaf per pole, weights sorted and summing to one;
// the identity pose is the rest pose and bending a limb moves only what is
// weighted to it; a skinned glb holds the skin; conversion keeps its input for
// refit(); quad export leaves no triangle after one Catmull-Clark level.
import Foundation
import XCTest
import PAMesh

/// The largest coordinate difference of two points.
private func maxDifference(_ a: SIMD3<Double>, _ b: SIMD3<Double>) -> Double {
    let d = a - b
    return max(Swift.abs(d.x), Swift.abs(d.y), Swift.abs(d.z))
}

final class RigTests: XCTestCase {
    static let creature = try! Mesh.exampleCreature(legs: 4, resolution: 32)

    private func converted() async throws -> Mesh {
        let options = ConvertOptions(slices: 40, fitTolerance: 0, reportDistance: false)
        return try await Mesh.convert(positions: Self.creature.positions, triangles: Self.creature.triangles,
                                options: options).mesh
    }

    func testRigCreateJointsAndWeights() async throws {
        let mesh = try await converted()
        let rig = try Rig(for: mesh)
        XCTAssertEqual(rig.vertexCount, try mesh.counts.vertices)
        let parents = try rig.parents()
        XCTAssertEqual(parents.count, rig.jointCount)
        XCTAssertGreaterThan(parents.count, 4)
        XCTAssertEqual(parents.first, .some(nil))
        for j in 1..<parents.count { XCTAssertTrue(parents[j].map { $0 < j } ?? false, "joint \(j)") }
        XCTAssertEqual(try rig.leaves().count, try mesh.counts.poles)
        XCTAssertEqual(try rig.jointPositions().count, parents.count)
        let nodes = try rig.nodes(), kinds = try mesh.skeletonNodeKinds()
        for leaf in try rig.leaves() { XCTAssertEqual(kinds[Int(nodes[leaf])], .pole) }
        for w in try rig.weights() {
            let sum = w.weights[0] + w.weights[1] + w.weights[2] + w.weights[3]
            XCTAssertEqual(sum, 1, accuracy: 1e-6)
            for k in 1..<4 { XCTAssertLessThanOrEqual(w.weights[k], w.weights[k - 1]) }
            for k in 0..<4 { XCTAssertLessThan(Int(w.joints[k]), parents.count) }
        }
        // Rooted at a pole: one leaf fewer.
        let pole = try mesh.poles()[0]
        XCTAssertEqual(try Rig(for: mesh, rootVertex: pole).leaves().count, try mesh.counts.poles - 1)
        // Bad arguments.
        XCTAssertEqual(assertPAMError(try Rig(for: mesh, rootVertex: try mesh.counts.vertices))?.status, .outOfRange)
        XCTAssertEqual(assertPAMError(try Rig(for: mesh, rootVertex: -1))?.status, .outOfRange)
        XCTAssertEqual(assertPAMError(try Rig(for: mesh, straightAngle: 0))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try Rig(for: mesh, straightAngle: .nan))?.status, .invalidArgument)
    }

    func testPose() async throws {
        var rig: Rig
        let rest: [SIMD3<Double>]
        do {
            let mesh = try await converted()
            rig = try Rig(for: mesh)
            rest = try mesh.positions()
        }  // the mesh is released: the rig keeps what it needs
        var q = rig.identityRotations
        let same = try rig.positions(posedBy: q)
        XCTAssertEqual(same.count, rest.count)
        for (a, b) in zip(same, rest) { XCTAssertLessThanOrEqual(maxDifference(a, b), 1e-9) }
        // A limb: from a leaf up to the child of the first branching joint.
        let parents = try rig.parents()
        var children = [Int](repeating: 0, count: parents.count)
        for case let p? in parents { children[p] += 1 }
        var limb = try rig.leaves()[0]
        while let parent = parents[limb], children[parent] == 1 { limb = parent }
        XCTAssertNotNil(parents[limb])
        func inLimb(_ joint: Int) -> Bool {
            var k: Int? = joint
            while let j = k, j != limb { k = parents[j] }
            return k == limb
        }
        q[limb] = SIMD4(cos(0.35), 0, sin(0.35), 0)  // 0.7 rad about y
        let posed = try rig.positions(posedBy: q)
        var moved = 0
        for (v, w) in try rig.weights().enumerated() {
            var touches = false
            for k in 0..<4 where w.weights[k] > 0 { touches = touches || inLimb(Int(w.joints[k])) }
            let d = maxDifference(posed[v], rest[v])
            if !touches { XCTAssertLessThanOrEqual(d, 1e-12, "vertex \(v) off the limb moved") }
            if d > 1e-6 { moved += 1 }
        }
        XCTAssertGreaterThan(moved, 10)
        // Rejected rotations.
        XCTAssertEqual(assertPAMError(try rig.positions(posedBy: Array(q.dropLast())))?.status, .invalidArgument)
        var bad = q
        bad[0] = SIMD4(.nan, 0, 0, 0)
        XCTAssertEqual(assertPAMError(try rig.positions(posedBy: bad))?.status, .nonFinite)
        bad[0] = SIMD4(0, 0, 0, 0)
        XCTAssertEqual(assertPAMError(try rig.positions(posedBy: bad))?.status, .invalidArgument)
    }

    func testSkinnedGLTFExport() async throws {
        let mesh = try await converted()
        let rig = try Rig(for: mesh)
        let dir = try temporaryDirectory(self)
        let path = dir.appendingPathComponent("creature.glb")
        try mesh.exportGLTF(to: path, regionColors: false, rig: rig)
        let data = try Data(contentsOf: path)
        XCTAssertEqual(data.prefix(4), Data("glTF".utf8))
        let length = data.subdata(in: 12..<16).withUnsafeBytes { $0.loadUnaligned(as: UInt32.self) }
        let json = try JSONSerialization.jsonObject(with: data.subdata(in: 20..<(20 + Int(length)))) as? [String: Any]
        let skins = json?["skins"] as? [[String: Any]]
        XCTAssertEqual(skins?.count, 1)
        XCTAssertEqual((skins?.first?["joints"] as? [Int])?.count, rig.jointCount)
        let attributes = ((json?["meshes"] as? [[String: Any]])?.first?["primitives"] as? [[String: Any]])?
            .first?["attributes"] as? [String: Any]
        XCTAssertNotNil(attributes?["JOINTS_0"])
        XCTAssertNotNil(attributes?["WEIGHTS_0"])
        // A rig of another mesh is refused and writes nothing.
        let other = try Rig(for: try Mesh.capsule())
        let wrong = dir.appendingPathComponent("wrong.glb")
        XCTAssertEqual(assertPAMError(try mesh.exportGLTF(to: wrong, rig: other))?.status, .invalidArgument)
        XCTAssertFalse(FileManager.default.fileExists(atPath: wrong.path))
    }

    func testKeptSourceAndRefit() async throws {
        let mesh = try await converted()
        let source = try XCTUnwrap(try mesh.source())
        XCTAssertEqual(bits(source.positions), bits(Self.creature.positions))
        XCTAssertEqual(source.triangles, Self.creature.triangles)
        let before = try MeshState(mesh)
        try await mesh.refit()
        let after = try MeshState(mesh)
        XCTAssertEqual(after.faces, before.faces)
        XCTAssertEqual(after.edgeKinds, before.edgeKinds)
        XCTAssertNotEqual(after.positionBits, before.positionBits)
        try mesh.undo()
        XCTAssertEqual(try MeshState(mesh), before)
        XCTAssertNotNil(try mesh.source(), "undo dropped the source")
        // A rejected source keeps the old one.
        XCTAssertEqual(assertPAMError(try mesh.setSource(positions: Self.creature.positions,
                                                         triangles: Array(Self.creature.triangles.dropLast(3))))?
            .status, .invalidMesh)
        XCTAssertEqual(try mesh.source()?.triangles.count, Self.creature.triangles.count)
        // It survives polar subdivision.
        try await mesh.subdividePolar()
        try await mesh.refit(iterations: 3)
        XCTAssertNil(try mesh.validate())
        // Without one, refit() fails and changes nothing.
        try mesh.removeSource()
        XCTAssertNil(try mesh.source())
        let state = try MeshState(mesh)
        let error = await assertPAMErrorAsync(try await mesh.refit())
        XCTAssertEqual(error?.status, .invalidArgument)
        XCTAssertTrue(error?.message.contains("no source mesh kept") ?? false)
        XCTAssertEqual(try MeshState(mesh), state)
        try mesh.setSource(positions: Self.creature.positions, triangles: Self.creature.triangles)
        XCTAssertNotNil(try mesh.source())
    }

    func testQuadMesh() async throws {
        let mesh = try await converted()
        let counts = try mesh.counts
        let q0 = try mesh.quadMesh(levels: 0)
        XCTAssertLessThan(q0.faces.filter { $0.count == 3 }.count, counts.triangles)
        let q1 = try mesh.quadMesh()
        XCTAssertEqual(q1.faces.filter { $0.count == 3 }.count, 0)
        XCTAssertTrue(q1.faces.allSatisfy { $0.count == 4 })
        let l1 = try mesh.quadMesh(levels: 1, limit: true)
        XCTAssertEqual(l1.faces, q1.faces)
        XCTAssertNotEqual(bits(l1.positions), bits(q1.positions))
        let dir = try temporaryDirectory(self)
        let path = dir.appendingPathComponent("quads.obj")
        try mesh.exportQuads(to: path)
        let text = try String(contentsOf: path, encoding: .utf8)
        XCTAssertEqual(text.split(separator: "\n").filter { $0.hasPrefix("f ") }.count, q1.faces.count)
        XCTAssertEqual(assertPAMError(try mesh.quadMesh(levels: 5))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try mesh.quadMesh(levels: 0, limit: true))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try mesh.exportQuads(to: dir.appendingPathComponent("q.stl")))?.status,
                       .io)
    }
}
