// Primitive operations of §3.1 through the Swift API: refineRegion (Figure 5a)
// and refineCoregion (Figure 5b) on every fixture — validity, counts, the
// returned ids, where the new vertices sit, the skeleton, exact undo/redo —
// and rejected calls that change neither the mesh nor the journal. Their
// inverses contractRegion and contractCoregion either contract (valid result,
// counts, exact undo/redo) or throw .notPAM and change nothing.
import XCTest
import PAMesh

final class OpsTests: XCTestCase {
    /// Name, Euler characteristic V − E + F, and a factory.
    private let fixtures: [(name: String, euler: Int, make: () throws -> Mesh)] = [
        ("capsule", 2, { try Mesh.capsule() }),
        ("capsule 1x5", 2, { try Mesh.capsule(ribLoops: 1, spines: 5) }),
        ("torus", 0, { try Mesh.torus() }),
        ("torus along z", 0, { try Mesh.torus(majorSegments: 5, minorSegments: 7, ribsAroundTube: false) }),
        ("octahedron", 2, { try Mesh.octahedron() }),
        ("octahedron x", 2, { try Mesh.octahedron(size: 2, poleAxis: .x) }),
        ("junction", 2, { try Mesh.junction() }),
        ("junction 1x1", 2, { try Mesh.junction(arcVertices: 1, loopsPerBranch: 1) }),
    ]

    private let parameters = [0.25, 0.5, 0.7]

    // MARK: - Helpers

    /// The smallest face id carrying each label (region or co-region id).
    private func firstFaces(_ labels: [Int]) -> [Int] {
        var first = [Int: Int]()
        for (face, label) in labels.enumerated() where first[label] == nil { first[label] = Int(face) }
        return first.keys.sorted().map { first[$0]! }
    }

    private func key(_ a: Int, _ b: Int) -> Edge { Edge(min(a, b), max(a, b)) }

    /// Every edge's kind, keyed by its sorted end vertices.
    private func edgeTable(_ mesh: Mesh) throws -> [Edge: EdgeKind] {
        var table = [Edge: EdgeKind]()
        for (edge, kind) in zip(try mesh.edges(), try mesh.edgeKinds()) { table[key(edge.v0, edge.v1)] = kind }
        return table
    }

    /// Spine and rib neighbours of `v`, sorted.
    private func neighbours(_ table: [Edge: EdgeKind], _ v: Int) -> (spines: [Int], ribs: [Int]) {
        var spines = [Int](), ribs = [Int]()
        for (edge, kind) in table where edge.v0 == v || edge.v1 == v {
            let w = edge.v0 == v ? edge.v1 : edge.v0
            if kind == .rib { ribs.append(w) } else { spines.append(w) }
        }
        return (spines.sorted(), ribs.sorted())
    }

    private func valences(_ mesh: Mesh) throws -> [Int] {
        var valence = [Int](repeating: 0, count: try mesh.counts.vertices)
        for edge in try mesh.edges() {
            valence[Int(edge.v0)] += 1
            valence[Int(edge.v1)] += 1
        }
        return valence
    }

    /// The end of the old edge (a, b) that p sits t from (`p = end + t (other − end)`):
    /// `.from(a)`, `.from(b)`, `.both` when both fit (t = 1/2), or `.neither`.
    private enum End: Equatable { case from(Int), both, neither }
    private func placement(_ positions: [SIMD3<Double>], _ a: Int, _ b: Int, _ p: SIMD3<Double>,
                           _ t: Double) -> End {
        let pa = positions[Int(a)], pb = positions[Int(b)]
        func near(_ q: SIMD3<Double>) -> Bool {
            let scale = 1 + abs(pa.x) + abs(pb.x) + abs(pa.y) + abs(pb.y) + abs(pa.z) + abs(pb.z)
            let d = p - q
            return max(abs(d.x), abs(d.y), abs(d.z)) <= 1e-12 * scale
        }
        let fromA = near(pa + t * (pb - pa)), fromB = near(pb + t * (pa - pb))
        if fromA && fromB { return .both }
        return fromA ? .from(a) : fromB ? .from(b) : .neither
    }

    /// One new journal step that undoes and redoes bit-identically.
    private func checkUndoRedo(_ mesh: Mesh, before: MeshState, counts: Counts, journal: JournalInfo,
                               _ what: String) throws {
        let after = try MeshState(mesh)
        let afterCounts = try mesh.counts
        let info = try mesh.journalInfo
        XCTAssertEqual(info.undoSteps, journal.undoSteps + 1, what)
        XCTAssertEqual(info.redoSteps, 0, what)
        XCTAssertGreaterThan(info.bytes, journal.bytes, what)
        try mesh.undo()
        XCTAssertEqual(try MeshState(mesh), before, "\(what): undo is not bit-identical")
        XCTAssertEqual(try mesh.counts, counts, "\(what): undo did not restore the counts")
        try mesh.redo()
        XCTAssertEqual(try MeshState(mesh), after, "\(what): redo is not bit-identical")
        XCTAssertEqual(try mesh.counts, afterCounts, "\(what): redo did not restore the counts")
    }

    private func checkRefineRegion(_ mesh: Mesh, face: Int, t: Double, euler: Int, _ what: String) throws {
        let before = try MeshState(mesh)
        let counts = try mesh.counts
        let journal = try mesh.journalInfo
        let oldPositions = try mesh.positions()
        let oldTable = try edgeTable(mesh)
        let oldValences = try valences(mesh)
        let oldNodes = try mesh.vertexNodes()
        let poles = Set(try mesh.poles())
        let regions = try mesh.faceRegions()
        let region = regions[Int(face)]
        let members = regions.indices.filter { regions[$0] == region }
        let polar = try mesh.regionKinds()[Int(region)] == .polar
        let faces = try mesh.faces()
        let smallest = members.flatMap { faces[$0] }.min()!
        let n = members.count

        let ids = try mesh.refineRegion(containing: face, at: t)

        XCTAssertEqual(ids, (0..<n).map { Int(counts.vertices + $0) }, "\(what): new ids")
        XCTAssertNil(try mesh.validate(), what)
        let after = try mesh.counts
        var want = counts
        want.vertices += n; want.edges += 2 * n; want.faces += n; want.quads += n
        want.ribEdges += n; want.spineEdges += n
        want.regions += 1; want.annularRegions += 1; want.ribLoops += 1
        want.skeletonNodes += 1; want.skeletonArcs += 1
        XCTAssertEqual(after, want, "\(what): counts")
        XCTAssertEqual(after.vertices - after.edges + after.faces, euler, what)
        let positions = try mesh.positions()
        XCTAssertEqual(bits(Array(positions.prefix(counts.vertices))), bits(oldPositions),
                       "\(what): an existing vertex moved")
        XCTAssertEqual(Array(try valences(mesh).prefix(counts.vertices)), oldValences, "\(what): valences")
        XCTAssertEqual(Set(try mesh.poles()), poles, what)

        // The new vertices split old spines of the region at t (from the rib
        // loop of a fan, from the smallest id's side of a ring) and form one
        // new simple rib loop.
        let table = try edgeTable(mesh)
        for v in ids {
            let (spines, ribs) = neighbours(table, v)
            guard spines.count == 2, ribs.count == 2 else {
                XCTFail("\(what): vertex \(v) has spines \(spines), ribs \(ribs)")
                continue
            }
            XCTAssertTrue(ribs.allSatisfy { Int($0) >= counts.vertices }, "\(what): vertex \(v) rib to an old vertex")
            let (a, b) = (spines[0], spines[1])
            XCTAssertEqual(oldTable[key(a, b)], .spine, "\(what): vertex \(v) is not on an old spine")
            switch placement(oldPositions, a, b, positions[Int(v)], t) {
            case .neither:
                XCTFail("\(what): vertex \(v) is not at t = \(t) along (\(a), \(b))")
            case .both:
                break
            case .from(let end):
                let other = end == a ? b : a
                if polar {
                    XCTAssertTrue(!poles.contains(end) && poles.contains(other), "\(what): measured from the pole")
                } else if oldNodes[Int(a)] != oldNodes[Int(b)] {
                    XCTAssertEqual(oldNodes[Int(end)], oldNodes[Int(smallest)], "\(what): measured from the wrong side")
                }
            }
        }
        let nodes = try mesh.vertexNodes()
        let loops = Set(ids.map { nodes[Int($0)] })
        XCTAssertEqual(loops.count, 1, "\(what): the new vertices are not one rib loop")
        if let node = loops.first {
            XCTAssertLessThan(Int(node), after.ribLoops, what)
            XCTAssertEqual(try mesh.skeletonNodeKinds()[Int(node)], .loop, what)
        }

        try checkUndoRedo(mesh, before: before, counts: counts, journal: journal, what)
    }

    private func checkRefineCoregion(_ mesh: Mesh, face: Int, t: Double, euler: Int, _ what: String) throws {
        let before = try MeshState(mesh)
        let counts = try mesh.counts
        let journal = try mesh.journalInfo
        let oldPositions = try mesh.positions()
        let oldTable = try edgeTable(mesh)
        let oldValences = try valences(mesh)
        let arcs = try mesh.skeletonArcs()
        let nodeKinds = try mesh.skeletonNodeKinds()
        let poles = Set(try mesh.poles())
        let coregions = try mesh.faceCoregions()
        let coregion = coregions[Int(face)]
        let members = coregions.indices.filter { coregions[$0] == coregion }
        let faces = try mesh.faces()
        var ribs = Set<Edge>()
        var trianglesAt = [Int: Int]()
        for f in members {
            let corners = faces[f]
            for (i, v) in corners.enumerated() {
                let k = key(v, corners[(i + 1) % corners.count])
                if oldTable[k] == .rib { ribs.insert(k) }
                if poles.contains(v) { trianglesAt[v, default: 0] += 1 }
            }
        }
        let triangles = members.filter { faces[$0].count == 3 }.count
        let r = ribs.count, nf = members.count
        let smallest = members.flatMap { faces[$0] }.min()!

        let ids = try mesh.refineCoregion(containing: face, at: t)

        XCTAssertEqual(ids, (0..<r).map { Int(counts.vertices + $0) }, "\(what): new ids")
        XCTAssertNil(try mesh.validate(), what)
        let after = try mesh.counts
        var want = counts
        want.vertices += r; want.edges += r + nf; want.faces += nf
        want.triangles += triangles; want.quads += nf - triangles
        want.ribEdges += r; want.spineEdges += nf; want.coregions += 1
        XCTAssertEqual(after, want, "\(what): counts")
        XCTAssertEqual(after.vertices - after.edges + after.faces, euler, what)
        XCTAssertEqual(try mesh.skeletonArcs(), arcs, "\(what): the skeleton's arcs changed")
        XCTAssertEqual(try mesh.skeletonNodeKinds(), nodeKinds, "\(what): the skeleton's nodes changed")
        let positions = try mesh.positions()
        XCTAssertEqual(bits(Array(positions.prefix(counts.vertices))), bits(oldPositions),
                       "\(what): an existing vertex moved")
        // Each pole at an end gains one spine per co-region triangle there;
        // every other old vertex keeps its valence.
        var wantValences = oldValences
        for (pole, k) in trianglesAt { wantValences[Int(pole)] += k }
        XCTAssertEqual(Array(try valences(mesh).prefix(counts.vertices)), wantValences, "\(what): valences")
        XCTAssertEqual(Set(try mesh.poles()), poles, what)

        // The new vertices split the co-region's ribs at t, all from one side
        // (the smallest id's); their spines lead to new vertices or poles.
        let table = try edgeTable(mesh)
        var froms = Set<Int>(), tos = Set<Int>()
        for v in ids {
            let (spines, newRibs) = neighbours(table, v)
            guard spines.count == 2, newRibs.count == 2 else {
                XCTFail("\(what): vertex \(v) has spines \(spines), ribs \(newRibs)")
                continue
            }
            XCTAssertTrue(spines.allSatisfy { Int($0) >= counts.vertices || poles.contains($0) },
                          "\(what): vertex \(v) has a spine to an old vertex")
            let (a, b) = (newRibs[0], newRibs[1])
            XCTAssertTrue(ribs.contains(key(a, b)), "\(what): vertex \(v) is not on a rib of the co-region")
            switch placement(oldPositions, a, b, positions[Int(v)], t) {
            case .neither:
                XCTFail("\(what): vertex \(v) is not at t = \(t) along (\(a), \(b))")
            case .both:
                break
            case .from(let end):
                froms.insert(end)
                tos.insert(end == a ? b : a)
            }
        }
        XCTAssertTrue(froms.isDisjoint(with: tos), "\(what): the ribs are not all measured from one side")
        if !froms.isEmpty && !poles.contains(smallest) {
            XCTAssertTrue(froms.contains(smallest), "\(what): not measured from the smallest id's side")
        }

        try checkUndoRedo(mesh, before: before, counts: counts, journal: journal, what)
    }

    // MARK: - Tests

    func testRefineEveryRegionOfEveryFixture() throws {
        for fixture in fixtures {
            let faces = firstFaces(try fixture.make().faceRegions())
            XCTAssertFalse(faces.isEmpty, fixture.name)
            for (i, face) in faces.enumerated() {
                let t = parameters[i % parameters.count]
                try checkRefineRegion(try fixture.make(), face: face, t: t, euler: fixture.euler,
                                      "\(fixture.name), region \(i) (face \(face)), t = \(t)")
            }
        }
    }

    func testRefineEveryCoregionOfEveryFixture() throws {
        for fixture in fixtures {
            let faces = firstFaces(try fixture.make().faceCoregions())
            XCTAssertFalse(faces.isEmpty, fixture.name)
            for (i, face) in faces.enumerated() {
                let t = parameters[i % parameters.count]
                try checkRefineCoregion(try fixture.make(), face: face, t: t, euler: fixture.euler,
                                        "\(fixture.name), co-region \(i) (face \(face)), t = \(t)")
            }
        }
    }

    func testDefaultParameterIsOneHalf() throws {
        let a = try Mesh.capsule(), b = try Mesh.capsule()
        XCTAssertEqual(try a.refineRegion(containing: 3), try b.refineRegion(containing: 3, at: 0.5))
        XCTAssertEqual(try a.refineCoregion(containing: 20), try b.refineCoregion(containing: 20, at: 0.5))
        XCTAssertEqual(try MeshState(a), try MeshState(b))
    }

    /// Stacked refinements (on new faces too) undo and redo exactly, and a
    /// refinement after an undo clears the redo list.
    func testRandomRefinementsUndoAndRedoExactly() throws {
        var rng = SplitMix64(seed: 0x0F5_2EF1_4E00_0001)
        for fixture in fixtures {
            let mesh = try fixture.make()
            var states = [try MeshState(mesh)]
            for step in 0..<8 {
                let faces = try mesh.counts.faces
                let face = Int(rng.below(faces))
                let t = rng.uniform(0.1, 0.9)
                let region = rng.below(2) == 0
                let what = "\(fixture.name), step \(step): \(region ? "region" : "co-region") of face \(face), t = \(t)"
                if region {
                    try checkRefineRegion(mesh, face: face, t: t, euler: fixture.euler, what)
                } else {
                    try checkRefineCoregion(mesh, face: face, t: t, euler: fixture.euler, what)
                }
                states.append(try MeshState(mesh))
            }
            for step in stride(from: 8, to: 0, by: -1) {
                try mesh.undo()
                XCTAssertEqual(try MeshState(mesh), states[step - 1], "\(fixture.name): undo to \(step - 1)")
            }
            XCTAssertEqual(assertPAMError(try mesh.undo())?.status, .nothingToUndo)
            for step in 1...8 {
                try mesh.redo()
                XCTAssertEqual(try MeshState(mesh), states[step], "\(fixture.name): redo to \(step)")
            }
            XCTAssertEqual(assertPAMError(try mesh.redo())?.status, .nothingToRedo)
            try mesh.undo()
            try mesh.undo()
            XCTAssertEqual(try mesh.journalInfo.redoSteps, 2)
            try mesh.refineRegion(containing: 0)
            XCTAssertEqual(try mesh.journalInfo.redoSteps, 0, "\(fixture.name): a refinement keeps the redo list")
            XCTAssertEqual(try mesh.journalInfo.undoSteps, 7)
        }
    }

    func testErrorsChangeNothing() throws {
        for fixture in fixtures {
            let mesh = try fixture.make()
            // An undo step and a redo step to keep intact.
            try mesh.refineRegion(containing: 0)
            try mesh.refineCoregion(containing: 0)
            try mesh.undo()
            let state = try MeshState(mesh)
            let journal = try mesh.journalInfo
            XCTAssertEqual(journal.undoSteps, 1)
            XCTAssertEqual(journal.redoSteps, 1)
            let faces = Int(try mesh.counts.faces)

            func rejected(_ status: PAMStatus, _ what: String, _ call: () throws -> [Int]) throws -> PAMError? {
                let error = assertPAMError(try call())
                XCTAssertEqual(error?.status, status, "\(fixture.name), \(what): \(String(describing: error))")
                XCTAssertEqual(error?.code, status.rawValue, what)
                XCTAssertFalse(error?.message.isEmpty ?? true, "\(what): no message")
                XCTAssertEqual(try MeshState(mesh), state, "\(fixture.name), \(what): the mesh changed")
                XCTAssertEqual(try mesh.journalInfo, journal, "\(fixture.name), \(what): the journal changed")
                return error
            }

            let refinements: [(String, (Int, Double) throws -> [Int])] = [
                ("refineRegion", { try mesh.refineRegion(containing: $0, at: $1) }),
                ("refineCoregion", { try mesh.refineCoregion(containing: $0, at: $1) }),
            ]
            for (name, refine) in refinements {
                let error = try rejected(.outOfRange, "\(name) face \(faces)") { try refine(faces, 0.5) }
                XCTAssertTrue(error?.message.contains("face") ?? false, "message: \(String(describing: error))")
                _ = try rejected(.outOfRange, "\(name) face +1000") { try refine(faces + 1000, 0.5) }
                _ = try rejected(.outOfRange, "\(name) face max") { try refine(Int.max, 0.5) }
                for t in [0.0, 1.0, .nan, -0.0, -0.25, 1.5, .infinity, -.infinity, 1.0.nextUp] {
                    _ = try rejected(.invalidArgument, "\(name) t = \(t)") { try refine(0, t) }
                    _ = try rejected(.invalidArgument, "\(name) t = \(t), last face") { try refine(faces - 1, t) }
                }
            }
            try mesh.redo()
            XCTAssertNil(try mesh.validate(), fixture.name)
        }
    }

    func testRefinementsInAGroupAreOneStep() throws {
        let mesh = try Mesh.junction()
        let before = try MeshState(mesh)
        let (first, second) = try mesh.group("refine twice") {
            (try mesh.refineRegion(containing: 0, at: 0.3),
             try mesh.refineCoregion(containing: try mesh.counts.faces - 1, at: 0.6))
        }
        XCTAssertEqual(second.first, first.last.map { $0 + 1 })
        XCTAssertNil(try mesh.validate())
        let after = try MeshState(mesh)
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 1)
        try mesh.undo()
        XCTAssertEqual(try MeshState(mesh), before)
        try mesh.redo()
        XCTAssertEqual(try MeshState(mesh), after)
    }

    // MARK: - Contraction

    /// The refinement fixtures and two more capsules, with how many regions
    /// and co-regions contraction must refuse (each tried on a fresh mesh): a
    /// fan needs a ring of quads beyond it to become the new fan, and a
    /// co-region crossing loops of three vertices would leave loops of two.
    private var contractionFixtures: [(name: String, euler: Int, make: () throws -> Mesh,
                                       refusedRegions: Int, refusedCoregions: Int)] {
        let refusals: [String: (Int, Int)] = [
            "capsule 1x5": (2, 0), "octahedron": (2, 0), "octahedron x": (2, 0),
        ]
        var all = fixtures.map { f in
            (name: f.name, euler: f.euler, make: f.make, refusedRegions: refusals[f.name]?.0 ?? 0,
             refusedCoregions: refusals[f.name]?.1 ?? 0)
        }
        all.append((name: "capsule 2x8", euler: 2, make: { try Mesh.capsule(ribLoops: 2, spines: 8) },
                    refusedRegions: 0, refusedCoregions: 0))
        all.append((name: "capsule 3x3", euler: 2, make: { try Mesh.capsule(ribLoops: 3, spines: 3) },
                    refusedRegions: 0, refusedCoregions: 3))
        return all
    }

    private func kindTally(_ kinds: [NodeKind]) -> [NodeKind: Int] {
        kinds.reduce(into: [:]) { $0[$1, default: 0] += 1 }
    }

    /// Contracts the region (or co-region) of `face`. Returns true when it
    /// contracted (and was checked), false when it was refused with .notPAM
    /// and changed nothing.
    @discardableResult
    private func checkContract(_ mesh: Mesh, face: Int, coregion: Bool, euler: Int, _ what: String) throws
        -> Bool {
        let before = try MeshState(mesh)
        let counts = try mesh.counts
        let journal = try mesh.journalInfo
        let table = try edgeTable(mesh)
        let faces = try mesh.faces()
        let labels = coregion ? try mesh.faceCoregions() : try mesh.faceRegions()
        let members = labels.indices.filter { labels[$0] == labels[Int(face)] }
        let nodeKinds = kindTally(try mesh.skeletonNodeKinds())
        let polar = try !coregion && mesh.regionKinds()[Int(labels[Int(face)])] == .polar
        let poles = Set(try mesh.poles())
        var want = counts
        let n = members.count
        if coregion {
            // One vertex per rib; the spines on the two sides merge, one per face.
            var ribs = Set<Edge>()
            for f in members {
                let corners = faces[f]
                for (i, v) in corners.enumerated() {
                    let k = key(v, corners[(i + 1) % corners.count])
                    if table[k] == .rib { ribs.insert(k) }
                }
            }
            let triangles = members.filter { faces[$0].count == 3 }.count
            want.vertices -= ribs.count; want.edges -= ribs.count + n; want.faces -= n
            want.triangles -= triangles; want.quads -= n - triangles
            want.ribEdges -= ribs.count; want.spineEdges -= n; want.coregions -= 1
        } else {
            // A ring's loops merge, or a fan's loop merges into its pole and the
            // ring beyond becomes the fan: n quads, a loop and an annular region fewer.
            want.vertices -= n; want.edges -= 2 * n; want.faces -= n; want.quads -= n
            want.ribEdges -= n; want.spineEdges -= n; want.regions -= 1; want.annularRegions -= 1
            want.ribLoops -= 1; want.skeletonNodes -= 1; want.skeletonArcs -= 1
        }

        do {
            if coregion { try mesh.contractCoregion(containing: face) } else { try mesh.contractRegion(containing: face) }
        } catch let error as PAMError {
            XCTAssertEqual(error.status, .notPAM, "\(what): \(error)")
            XCTAssertEqual(error.code, PAMStatus.notPAM.rawValue, what)
            XCTAssertTrue(error.message.contains(coregion ? "contract_coregion" : "contract_region"),
                          "\(what): message \(error.message)")
            XCTAssertEqual(try MeshState(mesh), before, "\(what): a refusal changed the mesh")
            XCTAssertEqual(try mesh.journalInfo, journal, "\(what): a refusal changed the journal")
            XCTAssertEqual(try mesh.counts, counts, what)
            return false
        }
        XCTAssertNil(try mesh.validate(), what)
        let after = try mesh.counts
        XCTAssertEqual(after, want, "\(what): counts")
        XCTAssertEqual(after.vertices - after.edges + after.faces, euler, what)
        if coregion {
            XCTAssertEqual(kindTally(try mesh.skeletonNodeKinds()), nodeKinds, "\(what): the skeleton's nodes changed")
        }
        // Surviving faces below the new count keep their ids; each freed slot
        // takes the current last face, from the highest slot down. Corners are
        // renumbered, but sizes are predictable: a quad beyond a fan loses
        // its two loop corners to the pole and becomes a triangle.
        let newFaces = try mesh.faces()
        var loop = Set<Int>()
        if polar {
            for f in members { for v in faces[f] where !poles.contains(v) { loop.insert(v) } }
        }
        var slot = Array(0..<faces.count)
        var live = faces.count
        for f in members.sorted(by: >) {
            live -= 1
            if f != live { slot[f] = slot[live] }
        }
        XCTAssertEqual(newFaces.count, live, what)
        for i in 0..<min(live, newFaces.count) {
            let old = faces[slot[i]]
            let onLoop = old.filter { loop.contains($0) }.count
            let size = old.count - onLoop + (onLoop > 0 ? 1 : 0)
            XCTAssertEqual(newFaces[i].count, size, "\(what): face \(i) (old face \(slot[i])) size")
        }
        try checkUndoRedo(mesh, before: before, counts: counts, journal: journal, what)
        return true
    }

    private func contractEveryGroup(coregion: Bool) throws {
        for fixture in contractionFixtures {
            let probe = try fixture.make()
            let labels = coregion ? try probe.faceCoregions() : try probe.faceRegions()
            let regions = try probe.faceRegions()
            let kinds = try probe.regionKinds()
            var refused = [Int]()
            for (i, face) in firstFaces(labels).enumerated() {
                let what = "\(fixture.name), \(coregion ? "co-region" : "region") \(i) (face \(face))"
                if try !checkContract(try fixture.make(), face: face, coregion: coregion, euler: fixture.euler, what) {
                    refused.append(face)
                }
            }
            XCTAssertEqual(refused.count, coregion ? fixture.refusedCoregions : fixture.refusedRegions,
                           "\(fixture.name): refused at faces \(refused)")
            if !coregion {
                XCTAssertTrue(refused.allSatisfy { kinds[Int(regions[Int($0)])] == .polar },
                              "\(fixture.name): only fans are refused")
            }
        }
    }

    func testContractEveryRegionOfEveryFixture() throws { try contractEveryGroup(coregion: false) }

    func testContractEveryCoregionOfEveryFixture() throws { try contractEveryGroup(coregion: true) }

    func testContractionRefusals() throws {
        // Either fan of the octahedron: the other fan is beyond its loop.
        let octahedron = try Mesh.octahedron()
        let state = try MeshState(octahedron)
        for face in firstFaces(try octahedron.faceRegions()) {
            let error = assertPAMError(try octahedron.contractRegion(containing: face))
            XCTAssertEqual(error?.status, .notPAM)
            XCTAssertFalse(error?.message.isEmpty ?? true)
            XCTAssertEqual(try MeshState(octahedron), state)
            XCTAssertEqual(try octahedron.journalInfo.undoSteps, 0)
        }
        // Two rib loops: a fan has a ring of quads beyond it and goes; then
        // the two fans face each other.
        let capsule = try Mesh.capsule(ribLoops: 2)
        try capsule.contractRegion(containing: 0)
        XCTAssertNil(try capsule.validate())
        XCTAssertEqual(try capsule.counts.ribLoops, 1)
        XCTAssertEqual(try capsule.counts.poles, 2)
        XCTAssertEqual(assertPAMError(try capsule.contractRegion(containing: 0))?.status, .notPAM)
        // Three spines: every co-region would leave loops of two vertices.
        let thin = try Mesh.capsule(ribLoops: 3, spines: 3)
        for face in firstFaces(try thin.faceCoregions()) {
            XCTAssertEqual(assertPAMError(try thin.contractCoregion(containing: face))?.status, .notPAM)
        }
        XCTAssertEqual(try thin.journalInfo.undoSteps, 0)
    }

    func testContractionErrorsChangeNothing() throws {
        for fixture in contractionFixtures {
            let mesh = try fixture.make()
            try mesh.refineRegion(containing: 0)
            try mesh.refineCoregion(containing: 0)
            try mesh.undo()
            let state = try MeshState(mesh)
            let journal = try mesh.journalInfo
            let faces = Int(try mesh.counts.faces)
            let contractions: [(String, (Int) throws -> Void)] = [
                ("contractRegion", { try mesh.contractRegion(containing: $0) }),
                ("contractCoregion", { try mesh.contractCoregion(containing: $0) }),
            ]
            for (name, contract) in contractions {
                for face in [faces, faces + 1000, Int.max] {
                    let error = assertPAMError(try contract(face))
                    XCTAssertEqual(error?.status, .outOfRange, "\(fixture.name), \(name)(\(face))")
                    XCTAssertTrue(error?.message.contains("face") ?? false, "\(String(describing: error))")
                    XCTAssertEqual(try MeshState(mesh), state, "\(fixture.name), \(name)(\(face)) changed the mesh")
                    XCTAssertEqual(try mesh.journalInfo, journal, "\(fixture.name), \(name)(\(face)) changed the journal")
                }
            }
            try mesh.redo()
            XCTAssertNil(try mesh.validate(), fixture.name)
        }
    }

    /// A seeded mix of refinements and contractions on the small junction,
    /// each checked, then all undone and redone bit for bit.
    func testRandomRefinementsAndContractionsUndoAndRedoExactly() throws {
        var rng = SplitMix64(seed: 0xC0A7_AC7E_D000_0003)
        let mesh = try Mesh.junction(arcVertices: 1, loopsPerBranch: 1)
        var states = [try MeshState(mesh)]
        var succeeded = [0, 0, 0, 0], refused = 0
        let names = ["refine region", "refine co-region", "contract region", "contract co-region"]
        for call in 0..<60 {
            let face = Int(rng.below(try mesh.counts.faces))
            let op = rng.below(4)
            let t = rng.uniform(0.1, 0.9)
            let what = "call \(call): \(names[op]) of face \(face), t = \(t)"
            switch op {
            case 0: try checkRefineRegion(mesh, face: face, t: t, euler: 2, what)
            case 1: try checkRefineCoregion(mesh, face: face, t: t, euler: 2, what)
            default:
                if try !checkContract(mesh, face: face, coregion: op == 3, euler: 2, what) {
                    refused += 1
                    XCTAssertEqual(try MeshState(mesh), states.last, "\(what): refused but changed")
                    continue
                }
            }
            succeeded[op] += 1
            states.append(try MeshState(mesh))
            XCTAssertEqual(try mesh.journalInfo.undoSteps, states.count - 1, what)
        }
        XCTAssertTrue(succeeded.allSatisfy { $0 > 0 }, "every operation succeeds at least once: \(succeeded)")
        XCTAssertGreaterThan(refused, 0, "the sequence never met a refusal")
        let steps = states.count - 1
        for step in stride(from: steps, to: 0, by: -1) {
            try mesh.undo()
            XCTAssertEqual(try MeshState(mesh), states[step - 1], "undo to \(step - 1)")
        }
        XCTAssertEqual(assertPAMError(try mesh.undo())?.status, .nothingToUndo)
        for step in 1...steps {
            try mesh.redo()
            XCTAssertEqual(try MeshState(mesh), states[step], "redo to \(step)")
        }
        XCTAssertEqual(assertPAMError(try mesh.redo())?.status, .nothingToRedo)
        XCTAssertNil(try mesh.validate())
    }
}
