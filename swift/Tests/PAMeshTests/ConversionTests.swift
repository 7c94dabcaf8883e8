// Triangle mesh -> PAM conversion (§4) through the Swift API: the built-in
// creature at low resolution (a few thousand triangles), so each conversion
// takes a fraction of a second.
import Foundation
import XCTest
import CPAMesh
import PAMesh

final class ConversionTests: XCTestCase {
    static let legs = 4
    static let creature = try! Mesh.exampleCreature(legs: legs, resolution: 32)

    private var positions: [SIMD3<Double>] { Self.creature.positions }
    private var triangles: [Int] { Self.creature.triangles }
    private var tips: [SIMD3<Double>] { Self.creature.tips }

    private func options(_ field: ScalarField = .automatic) -> ConvertOptions {
        ConvertOptions(slices: 40, field: field)
    }

    private func nearestVertex(_ point: SIMD3<Double>) -> Int {
        var best = 0
        for i in positions.indices where simdLength(positions[i] - point) < simdLength(positions[best] - point) {
            best = i
        }
        return Int(best)
    }

    func testExampleCreature() throws {
        XCTAssertEqual(tips.count, Self.legs + 2)
        XCTAssertEqual(triangles.count % 3, 0)
        XCTAssertGreaterThan(triangles.count / 3, 1000)
        XCTAssertEqual(Int(triangles.max()!), positions.count - 1)
        // Closed: every directed edge's reverse is there too.
        var directed = Set<UInt64>()
        for t in stride(from: 0, to: triangles.count, by: 3) {
            for k in 0..<3 {
                let a = UInt64(triangles[t + k]), b = UInt64(triangles[t + (k + 1) % 3])
                XCTAssertTrue(directed.insert(a << 32 | b).inserted, "directed edge \(a)-\(b) twice")
            }
        }
        XCTAssertTrue(directed.allSatisfy { directed.contains(($0 & 0xFFFF_FFFF) << 32 | $0 >> 32) })
        XCTAssertEqual(try Mesh.exampleCreature(legs: 0, resolution: 24).tips.count, 2)
        XCTAssertEqual(assertPAMError(try Mesh.exampleCreature(legs: 9, resolution: 24))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try Mesh.exampleCreature(legs: 2, resolution: 4))?.status, .invalidArgument)
    }

    func testAutomaticConversionGivesAValidPAMWithAPolePerTip() async throws {
        let (mesh, report) = try await Mesh.convert(positions: positions, triangles: triangles, options: options())
        XCTAssertNil(try mesh.validate())
        let counts = try mesh.counts
        XCTAssertEqual(report.poles, Self.legs + 2)
        XCTAssertEqual(counts.poles, report.poles)
        XCTAssertEqual(counts.faces, report.faces)
        XCTAssertEqual(try mesh.faces().count, report.faces)
        XCTAssertEqual(counts.quads, report.quads)
        XCTAssertEqual(counts.triangles, report.triangles)
        XCTAssertEqual(counts.regions, report.regions)
        XCTAssertEqual(counts.skeletonNodes, report.skeletonNodes)
        XCTAssertEqual(report.trianglesIn, triangles.count / 3)
        XCTAssertEqual(report.components, 1)
        XCTAssertEqual(report.genus, 0)
        XCTAssertGreaterThan(report.maxDistance, 0)
        XCTAssertLessThan(report.maxDistance, 0.05)
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 0)
        // Every tip got a pole.
        let points = try mesh.positions()
        let poles = try mesh.poles().map { points[Int($0)] }
        for tip in tips {
            let nearest = poles.map { simdLength($0 - tip) }.min()!
            XCTAssertLessThan(nearest, 0.08 * report.diagonal, "tip \(tip)")
        }
        // Positions as one flat array give the same mesh.
        let flat = positions.flatMap { [$0.x, $0.y, $0.z] }
        let (same, _) = try await Mesh.convert(flatPositions: flat, triangles: triangles, options: options())
        XCTAssertEqual(try MeshState(same), try MeshState(mesh))
    }

    func testDefaultsAreTheLibrarys() {
        let o = ConvertOptions()
        var c = pam_convert_options()
        pam_convert_options_init(&c)
        XCTAssertEqual(o.slices, Int(c.slices))
        XCTAssertEqual(o.targetEdge, c.target_edge)
        XCTAssertEqual(o.zeroLevelSamples, Int(c.zero_level_samples))
        XCTAssertEqual(o.adaptiveSampling, c.adaptive_sampling != 0)
        XCTAssertEqual(o.surfaceSpacing, c.surface_spacing != 0)
        XCTAssertEqual(o.fitTolerance, c.fit_tolerance)
        XCTAssertEqual(o.fitRounds, Int(c.fit_rounds))
        XCTAssertEqual(o.reportDistance, c.report_distance != 0)
        XCTAssertEqual(o.persistence, c.persistence)
        XCTAssertEqual(c.field, PAM_FIELD_AUTOMATIC)
        XCTAssertEqual(o.field, .automatic)
        XCTAssertGreaterThan(o.slices, 1)
    }

    func testGivenFieldRoundTrip() async throws {
        let f = try await Mesh.convertField(positions: positions, triangles: triangles, options: options())
        XCTAssertEqual(f.count, positions.count)
        XCTAssertEqual(f.min(), 0)
        XCTAssertEqual(f.max(), 1)
        let (auto, autoReport) = try await Mesh.convert(positions: positions, triangles: triangles, options: options())
        let (given, givenReport) = try await Mesh.convert(positions: positions, triangles: triangles,
                                                    options: options(.given(f)))
        XCTAssertNil(try given.validate())
        XCTAssertEqual(try MeshState(given), try MeshState(auto))
        XCTAssertEqual(givenReport.faces, autoReport.faces)
        XCTAssertEqual(givenReport.levels, autoReport.levels)
        // The automatic constraints hold their values in that field.
        let (vertices, values) = try Mesh.autoConstraints(positions: positions, triangles: triangles)
        XCTAssertEqual(vertices.count, Self.legs + 2)
        XCTAssertEqual(values.filter { $0 == 0 }.count, 1)
        XCTAssertEqual(values.filter { $0 == 1 }.count, Self.legs + 1)
        XCTAssertEqual(vertices.map { f[Int($0)] }, values)
    }

    func testHarmonicAndCoordinateFields() async throws {
        let head = nearestVertex(tips[0]), tail = nearestVertex(tips[1])
        let field = ScalarField.harmonic([head: 1, tail: 0])
        XCTAssertEqual(field, .harmonic(vertices: [min(head, tail), max(head, tail)],
                                        values: head < tail ? [1, 0] : [0, 1]))
        let f = try await Mesh.convertField(positions: positions, triangles: triangles, options: options(field))
        XCTAssertEqual(f[Int(head)], 1)
        XCTAssertEqual(f[Int(tail)], 0)
        let g = try Mesh.harmonicField(positions: positions, triangles: triangles, vertices: [head, tail],
                                       values: [1, 0])
        XCTAssertEqual(g.count, f.count)
        XCTAssertLessThan(zip(f, g).map { abs($0 - $1) }.max()!, 1e-12)
        let (mesh, report) = try await Mesh.convert(positions: positions, triangles: triangles, options: options(field))
        XCTAssertNil(try mesh.validate())
        XCTAssertEqual(report.poles, 2, "a harmonic field has its extrema at the constraints only")

        let y = try Mesh.coordinateField(positions: positions, axis: SIMD3(0, 3, 0))
        XCTAssertEqual(y, positions.map(\.y))
        let viaOptions = try await Mesh.convertField(positions: positions, triangles: triangles,
                                               options: options(.coordinate(axis: SIMD3(0, 1, 0))))
        XCTAssertEqual(viaOptions, positions.map(\.y))
        XCTAssertEqual(assertPAMError(try Mesh.coordinateField(positions: positions, axis: .zero))?.status,
                       .invalidArgument)
    }

    func testProgressReportsEveryStageInOrder() async throws {
        let calls = Recorder<ProgressUpdate>()
        let (mesh, _) = try await Mesh.convert(positions: positions, triangles: triangles, options: options(),
                                               progress: { calls.append($0) })
        XCTAssertNil(try mesh.validate())
        let seen = calls.values
        XCTAssertEqual(seen.first?.stage, .field)
        XCTAssertEqual(seen.last?.stage, .report)
        XCTAssertEqual(seen.last?.fraction, 1)
        XCTAssertTrue(seen.allSatisfy { $0.fraction >= 0 && $0.fraction <= 1 })
        var firstSeen = [ConvertStage]()
        for update in seen { if let stage = update.stage, !firstSeen.contains(stage) { firstSeen.append(stage) } }
        XCTAssertEqual(firstSeen, ConvertStage.allCases)
    }

    /// Cancelling the converting task at the first report of each stage
    /// stops there: CancellationError, no further report of that stage.
    func testTaskCancellationStopsAtEveryStage() async throws {
        for stop in ConvertStage.allCases {
            let seen = Recorder<ConvertStage>()
            let (positions, triangles, options) = (self.positions, self.triangles, self.options())
            let task = Task.detached {
                try await Mesh.convert(positions: positions, triangles: triangles, options: options) { update in
                    guard let stage = update.stage else { return }
                    seen.append(stage)
                    // The handler runs on the converting task: cancel that task.
                    if stage == stop { withUnsafeCurrentTask { $0?.cancel() } }
                }
            }
            do {
                _ = try await task.value
                XCTFail("the conversion was not cancelled at \(stop)")
            } catch is CancellationError {
            } catch {
                XCTFail("expected CancellationError at \(stop), got \(error)")
            }
            XCTAssertEqual(seen.values.last, stop)
            XCTAssertEqual(seen.values.filter { $0 == stop }.count, 1, "not called again after cancelling")
        }
    }

    func testBadInput() async throws {
        // Open: one triangle missing.
        let open = await assertPAMErrorAsync(try await Mesh.convert(positions: positions, triangles: Array(triangles.dropFirst(3)),
                                                   options: options()))
        XCTAssertEqual(open?.status, .invalidMesh)
        XCTAssertTrue(open?.message.contains("open") ?? false, String(describing: open?.message))

        var nan = positions
        nan[5].y = .nan
        let nonFinite = await assertPAMErrorAsync(try await Mesh.convert(positions: nan, triangles: triangles, options: options()))
        XCTAssertEqual(nonFinite?.status, .nonFinite)
        XCTAssertTrue(nonFinite?.message.contains("vertex 5") ?? false, String(describing: nonFinite?.message))

        var bad = triangles
        bad[22] = Int(positions.count + 3)  // triangle 7, third corner
        let range = await assertPAMErrorAsync(try await Mesh.convert(positions: positions, triangles: bad, options: options()))
        XCTAssertEqual(range?.status, .invalidArgument)
        XCTAssertTrue(range?.message.contains("triangle 7 uses vertex \(positions.count + 3)") ?? false,
                      String(describing: range?.message))

        let constant = await assertPAMErrorAsync(try await Mesh.convert(positions: positions, triangles: triangles,
                                                       options: options(.given(Array(repeating: 0.25,
                                                                                     count: positions.count)))))
        XCTAssertEqual(constant?.status, .invalidArgument)
        XCTAssertTrue(constant?.message.contains("constant") ?? false, String(describing: constant?.message))

        // Checked on the Swift side before C could read past an array.
        await assertStatus(.invalidArgument, try await Mesh.convert(positions: positions, triangles: triangles,
                                                       options: options(.given([1, 2, 3]))))
        await assertStatus(.invalidArgument, try await Mesh.convert(positions: positions, triangles: Array(triangles.dropLast()),
                                                       options: options()))
        await assertStatus(.invalidArgument, try await Mesh.convert(flatPositions: [1.0, 2.0], triangles: triangles))
        await assertStatus(.invalidArgument, try await Mesh.convert(positions: positions, triangles: triangles,
                                                       options: options(.harmonic(vertices: [0, 1],
                                                                                  values: [0]))))
        var few = options()
        few.slices = 1
        await assertStatus(.invalidArgument, try await Mesh.convert(positions: positions, triangles: triangles,
                                                       options: few))
        // A plateau is a degenerate critical point.
        let median = positions.map(\.x).sorted()[positions.count / 2]
        let plateau = positions.map { max($0.x, median) }
        await assertStatus(.conversionFailed, try await Mesh.convert(positions: positions, triangles: triangles,
                                                       options: options(.given(plateau))))
    }

    func testConvertFile() async throws {
        let dir = try temporaryDirectory(self)
        let url = dir.appendingPathComponent("creature.obj")
        var text = ""
        for p in positions { text += "v \(p.x) \(p.y) \(p.z)\n" }
        for t in stride(from: 0, to: triangles.count, by: 3) {
            text += "f \(triangles[t] + 1) \(triangles[t + 1] + 1) \(triangles[t + 2] + 1)\n"
        }
        try text.write(to: url, atomically: true, encoding: .utf8)
        let (mesh, report) = try await Mesh.convert(contentsOf: url, options: options())
        XCTAssertNil(try mesh.validate())
        XCTAssertEqual(report.poles, Self.legs + 2)
        let (fromArrays, _) = try await Mesh.convert(positions: positions, triangles: triangles, options: options())
        XCTAssertEqual(try MeshState(mesh), try MeshState(fromArrays))
        let missing = dir.appendingPathComponent("none.obj")
        await assertStatus(.io, try await Mesh.convert(contentsOf: missing))
        await assertStatus(.invalidArgument, try await Mesh.convert(contentsOf: url,
                                                       options: options(.given(Array(repeating: 0,
                                                                                     count: positions.count)))))
    }
}
