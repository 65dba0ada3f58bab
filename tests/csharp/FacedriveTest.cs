// The C interface from C# (Mono), through host/c/csharp/Facedrive.cs as a Unity plugin
// calls it: a rig loaded, frames solved and deformed into managed arrays, written out for
// tests/python/test_c_interface.py to compare with the C++ result; a bad file's error.
//   mono FacedriveTest.exe RIG METHOD FEATURES.f64 OUT_DIR
// FEATURES.f64: frames x features x 3 little-endian doubles. OUT_DIR gets positions.f32
// (frames x vertices x 3), normals.f32, weights.f32 (frames x shapes, a blendshape method)
// and rig.txt (counts, the default method, the first feature's name and vertex).
using System;
using System.IO;

static class FacedriveTest {
    static int Main(string[] args) {
        try {
            new Facedrive.Rig("/nonexistent/face.fdrig");
            Console.Error.WriteLine("a missing rig did not throw");
            return 1;
        } catch (Facedrive.FacedriveException e) {
            if (e.Status != Facedrive.Status.IoError || !e.Message.Contains("/nonexistent/face.fdrig")) {
                Console.Error.WriteLine("a missing rig: " + e.Status + ": " + e.Message);
                return 1;
            }
        }
        using (var rig = new Facedrive.Rig(args[0]))
        using (var solver = new Facedrive.Solver(rig, args[1])) {
            int n = rig.FeatureCount, v = rig.VertexCount, k = rig.ShapeCount;
            byte[] raw = File.ReadAllBytes(args[2]);
            var all = new double[raw.Length / 8];
            Buffer.BlockCopy(raw, 0, all, 0, raw.Length);
            int frames = all.Length / (3 * n);
            var features = new double[3 * n];
            var positions = new float[3 * v];
            var normals = new float[3 * v];
            var weights = new float[k];
            bool blend = solver.Method.StartsWith("blendshapes");
            using (var p = new BinaryWriter(File.Create(Path.Combine(args[3], "positions.f32"))))
            using (var q = new BinaryWriter(File.Create(Path.Combine(args[3], "normals.f32"))))
            using (var w = new BinaryWriter(File.Create(Path.Combine(args[3], "weights.f32")))) {
                for (int f = 0; f < frames; ++f) {
                    Array.Copy(all, f * 3 * n, features, 0, 3 * n);
                    solver.Solve(features);
                    solver.Deform(positions, normals);
                    foreach (float x in positions) p.Write(x);
                    foreach (float x in normals) q.Write(x);
                    if (blend) {
                        solver.Weights(weights);
                        foreach (float x in weights) w.Write(x);
                    }
                }
            }
            try {
                solver.Solve(new double[3]);
                Console.Error.WriteLine("a wrong count did not throw");
                return 1;
            } catch (Facedrive.FacedriveException e) {
                if (e.Status != Facedrive.Status.InvalidArgument) return 1;
            }
            File.WriteAllText(Path.Combine(args[3], "rig.txt"), string.Format("{0} {1} {2} {3} {4} {5} {6} {7}", v, rig.TriangleCount, n, k,
                                                                              rig.DefaultMethod, rig.FeatureName(0), rig.FeatureVertex(0), Facedrive.Rig.Version));
        }
        return 0;
    }
}
