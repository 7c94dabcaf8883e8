// The undo journal through the Swift API: bit-identical undo/redo over many
// mixed edits, groups, the redo list and the memory budget.
import XCTest
import PAMesh

final class JournalTests: XCTestCase {
    /// `count` distinct vertex ids out of 0..<n (a partial Fisher-Yates shuffle).
    private func randomIds(_ rng: inout SplitMix64, count: Int, of n: Int) -> [Int] {
        var pool = Array(0..<n)
        for i in 0..<count {
            pool.swapAt(i, i + rng.below(n - i))
        }
        return Array(pool.prefix(count))
    }

    /// A random invertible affine map as 16 row-major numbers: a rotation
    /// about a random axis (Rodrigues), a scale in [0.8, 1.25], a shift.
    private func randomTransform(_ rng: inout SplitMix64) -> [Double] {
        var axis = rng.point(1)
        while simdLength(axis) < 0.1 { axis = rng.point(1) }
        axis /= simdLength(axis)
        let angle = rng.uniform(-Double.pi, Double.pi)
        let s = rng.uniform(0.8, 1.25)
        let (c, sn, t) = (cos(angle), sin(angle), 1 - cos(angle))
        let (x, y, z) = (axis.x, axis.y, axis.z)
        let r: [[Double]] = [
            [t * x * x + c, t * x * y - sn * z, t * x * z + sn * y],
            [t * x * y + sn * z, t * y * y + c, t * y * z - sn * x],
            [t * x * z - sn * y, t * y * z + sn * x, t * z * z + c],
        ]
        let shift = rng.point(0.5)
        var m = [Double]()
        for i in 0..<3 {
            m += [s * r[i][0], s * r[i][1], s * r[i][2], shift[i]]
        }
        return m + [0, 0, 0, 1]
    }

    /// Moves `count` random vertices by random offsets.
    private func moveSubset(_ mesh: Mesh, _ rng: inout SplitMix64, count: Int) throws {
        let positions = try mesh.positions()
        let ids = randomIds(&rng, count: count, of: positions.count)
        try mesh.setPositions(ids.map { positions[Int($0)] + rng.point(0.2) }, ofVertices: ids)
    }

    func testHundredMixedEditsUndoAndRedoBitIdentically() throws {
        let mesh = try Mesh.junction()
        let n = try mesh.counts.vertices
        var rng = SplitMix64(seed: 0x5EED_1234_ABCD_0001)
        var states = [try MeshState(mesh)]
        var kinds = [String]()

        for step in 1...100 {
            switch rng.below(4) {
            case 0:
                kinds.append("subset")
                try moveSubset(mesh, &rng, count: 1 + rng.below(n))
            case 1:
                kinds.append("all")
                let positions = try mesh.positions()
                try mesh.setPositions(positions.map { $0 + rng.point(0.1) })
            case 2:
                kinds.append("transform")
                try mesh.transform(by: rowMajor(randomTransform(&rng)))
            default:
                kinds.append("group")
                try mesh.group("pair") {
                    try moveSubset(mesh, &rng, count: 1 + rng.below(8))
                    try mesh.transform(by: rowMajor(randomTransform(&rng)))
                }
            }
            let info = try mesh.journalInfo
            XCTAssertEqual(info.undoSteps, step, "step \(step) (\(kinds.last!))")
            XCTAssertEqual(info.redoSteps, 0)
            XCTAssertEqual(info.groupDepth, 0)
            let state = try MeshState(mesh)
            XCTAssertNotEqual(state.positionBits, states.last!.positionBits, "step \(step) moved nothing")
            states.append(state)
        }
        // The generator reached every kind of edit.
        XCTAssertEqual(Set(kinds), ["subset", "all", "transform", "group"])

        for step in stride(from: 100, to: 0, by: -1) {
            try mesh.undo()
            XCTAssertEqual(try MeshState(mesh), states[step - 1], "after undoing step \(step) (\(kinds[step - 1]))")
            let info = try mesh.journalInfo
            XCTAssertEqual(info.undoSteps, step - 1)
            XCTAssertEqual(info.redoSteps, 101 - step)
        }
        XCTAssertEqual(assertPAMError(try mesh.undo())?.status, .nothingToUndo)
        XCTAssertEqual(try MeshState(mesh), states[0])

        for step in 1...100 {
            try mesh.redo()
            XCTAssertEqual(try MeshState(mesh), states[step], "after redoing step \(step) (\(kinds[step - 1]))")
        }
        XCTAssertEqual(assertPAMError(try mesh.redo())?.status, .nothingToRedo)

        // A random walk of undos and redos lands on the recorded state every time.
        var cursor = 100
        for move in 0..<300 {
            if cursor > 0 && (cursor == 100 || rng.below(2) == 0) {
                try mesh.undo()
                cursor -= 1
            } else {
                try mesh.redo()
                cursor += 1
            }
            XCTAssertEqual(try MeshState(mesh), states[cursor], "walk move \(move) at step \(cursor)")
            XCTAssertEqual(try mesh.journalInfo.undoSteps, cursor)
        }
    }

    func testNewEditClearsRedo() throws {
        let mesh = try Mesh.capsule()
        var rng = SplitMix64(seed: 7)
        for _ in 0..<5 { try moveSubset(mesh, &rng, count: 3) }
        try mesh.undo()
        try mesh.undo()
        XCTAssertEqual(try mesh.journalInfo.redoSteps, 2)
        let before = try MeshState(mesh)
        try moveSubset(mesh, &rng, count: 3)
        XCTAssertEqual(try mesh.journalInfo.redoSteps, 0)
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 4)
        XCTAssertEqual(assertPAMError(try mesh.redo())?.status, .nothingToRedo)
        try mesh.undo()
        XCTAssertEqual(try MeshState(mesh), before)
    }

    func testGroupFoldsEditsIntoOneStep() throws {
        let mesh = try Mesh.capsule()
        let start = try MeshState(mesh)
        let value = try mesh.group("drag") { () -> Int in
            try mesh.setPositions([SIMD3(1, 2, 3), SIMD3(4, 5, 6)], ofVertices: [0, 1])
            XCTAssertEqual(try mesh.journalInfo.groupDepth, 1)
            // Nested groups make no step of their own.
            try mesh.group("inner") {
                try mesh.transform(by: rowMajor([1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]))
            }
            XCTAssertEqual(try mesh.journalInfo.groupDepth, 1)
            // Undo is not allowed inside an open group.
            XCTAssertEqual(assertPAMError(try mesh.undo())?.status, .groupState)
            return 42
        }
        XCTAssertEqual(value, 42)
        let info = try mesh.journalInfo
        XCTAssertEqual(info.undoSteps, 1)
        XCTAssertEqual(info.groupDepth, 0)
        XCTAssertEqual(try mesh.undoName, "drag")
        let moved = try mesh.positions()
        XCTAssertEqual(moved[0], SIMD3(1.5, 2, 3))
        XCTAssertEqual(moved[1], SIMD3(4.5, 5, 6))
        try mesh.undo()
        XCTAssertEqual(try MeshState(mesh), start)
        XCTAssertNil(try mesh.undoName)
    }

    func testGroupEndsWhenTheBodyThrows() throws {
        struct Stop: Error {}
        let mesh = try Mesh.capsule()
        let start = try MeshState(mesh)
        XCTAssertThrowsError(try mesh.group("failing") {
            try mesh.setPositions([SIMD3(7, 7, 7)], ofVertices: [2])
            throw Stop()
        }) { error in
            XCTAssertTrue(error is Stop, "the body's error comes through: \(error)")
        }
        let info = try mesh.journalInfo
        XCTAssertEqual(info.groupDepth, 0, "the group was closed")
        XCTAssertEqual(info.undoSteps, 1, "the edit before the error is one step")
        try mesh.undo()
        XCTAssertEqual(try MeshState(mesh), start)

        // A PAMError from inside the body ends the group too.
        XCTAssertThrowsError(try mesh.group {
            try mesh.setPositions([SIMD3(0, 0, 0)], ofVertices: [Int.max])
        }) { error in
            XCTAssertEqual((error as? PAMError)?.status, .outOfRange)
        }
        XCTAssertEqual(try mesh.journalInfo.groupDepth, 0)
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 0, "an empty group leaves no step")
    }

    func testGroupStateErrors() throws {
        let mesh = try Mesh.octahedron()
        XCTAssertEqual(assertPAMError(try mesh.endGroup())?.status, .groupState)
        try mesh.beginGroup("open")
        XCTAssertEqual(assertPAMError(try mesh.clearJournal())?.status, .groupState)
        try mesh.endGroup()
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 0)
    }

    func testBudgetAndClear() throws {
        let mesh = try Mesh.capsule()
        var rng = SplitMix64(seed: 99)
        try moveSubset(mesh, &rng, count: 4)
        try moveSubset(mesh, &rng, count: 4)
        var info = try mesh.journalInfo
        XCTAssertEqual(info.undoSteps, 2)
        XCTAssertGreaterThan(info.bytes, 0)
        XCTAssertEqual(info.budgetBytes, 256 << 20)
        try mesh.clearJournal()
        info = try mesh.journalInfo
        XCTAssertEqual(info.undoSteps, 0)
        XCTAssertEqual(info.redoSteps, 0)
        XCTAssertEqual(assertPAMError(try mesh.undo())?.status, .nothingToUndo)

        // A zero budget disables undo: edits still apply but keep no step.
        try mesh.setJournalBudget(0)
        let before = try mesh.positions()
        try moveSubset(mesh, &rng, count: 4)
        XCTAssertNotEqual(bits(try mesh.positions()), bits(before))
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 0)
        XCTAssertEqual(assertPAMError(try mesh.undo())?.status, .nothingToUndo)
        XCTAssertEqual(assertPAMError(try mesh.setJournalBudget(-1))?.status, .invalidArgument)
    }
}
