"""The standard picture of a hotpress run, rendered offscreen by ParaView.

Usage:
    xvfb-run -a pvbatch viz/snapshot.py RUN_DIR OUT.png [TIME_S]

Reads RUN_DIR/vtk/run.pvd (written by hotpress::viz::RunVisualization) at
TIME_S [s] (default: the last snapshot; otherwise the latest snapshot at or
before TIME_S) and writes OUT.png with two panels:

  left   the die and punches as a full axial section (the axisymmetric (r, z)
         mesh of the tooling, reflected about the axis), coloured by hoop
         stress [MPa], with the particles drawn at the real compact's position
         (the die frame of viz/display_frame.h: one scale factor S, press axis
         vertical), coloured by neck ratio a/rbar;
  right  the particles close up (the same blocks), coloured by neck ratio.

Without a tooling block (DEM-only runs) only the particles are drawn, in
both panels. Needs ParaView's Python (pvbatch) and, without a display, a
virtual X server (xvfb-run) or an offscreen ParaView build.
"""

import os
import sys

from paraview.simple import (AssignViewToLayout, Calculator, CreateLayout, CreateView,
                             ExtractBlock, GetColorTransferFunction, GetScalarBar, Glyph,
                             PVDReader, Reflect, Render, SaveScreenshot, Show, Text)


def usage():
    sys.stderr.write(__doc__)
    sys.exit(2)


def block_names(reader):
    """Names of the blocks of the PVD reader's output (tooling, particles, contacts)."""
    from paraview import servermanager
    data = servermanager.Fetch(reader)
    return [data.GetMetaData(k).Get(data.NAME()) for k in range(data.GetNumberOfBlocks())]


def colour_by(display, view, array, association, title, preset, value_range=None,
              corner='Lower Right Corner'):
    display.SetScalarBarVisibility(view, True)
    display.ColorArrayName = [association, array]
    lut = GetColorTransferFunction(array)
    lut.ApplyPreset(preset, True)
    if value_range is not None:
        lut.RescaleTransferFunction(value_range[0], value_range[1])
    else:
        display.RescaleTransferFunctionToDataRange(True, False)
    bar = GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ''
    bar.TitleColor = [0.0, 0.0, 0.0]
    bar.LabelColor = [0.0, 0.0, 0.0]
    bar.WindowLocation = corner
    bar.ScalarBarLength = 0.3
    return lut


def particle_glyphs(source):
    # spheres of the display radius (the radius in the die frame); the
    # sphere source has radius 0.5, hence the factor 2
    g = Glyph(Input=source, GlyphType='Sphere')
    g.ScaleArray = ['POINTS', 'display_radius']
    g.ScaleFactor = 2.0
    g.GlyphMode = 'All Points'
    g.GlyphType.ThetaResolution = 16
    g.GlyphType.PhiResolution = 12
    return g


def main(argv):
    if len(argv) < 3 or len(argv) > 4:
        usage()
    run_dir, out_png = argv[1], argv[2]
    series = os.path.join(run_dir, 'vtk', 'run.pvd')
    if not os.path.isfile(series):
        sys.stderr.write('snapshot.py: %s not found (was the run made with Output/vtk = true?)\n'
                         % series)
        sys.exit(1)
    reader = PVDReader(FileName=series)
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    if len(argv) == 4:
        wanted = float(argv[3])
        earlier = [t for t in times if t <= wanted]
        time = earlier[-1] if earlier else times[0]
    else:
        time = times[-1]
    reader.UpdatePipeline(time)
    names = block_names(reader)

    layout = CreateLayout('hotpress snapshot')
    overview = CreateView('RenderView')
    AssignViewToLayout(view=overview, layout=layout, hint=0)
    layout.SplitHorizontal(0, 0.5)
    closeup = CreateView('RenderView')
    AssignViewToLayout(view=closeup, layout=layout, hint=2)
    for v in (overview, closeup):
        v.ViewTime = time
        v.OrientationAxesVisibility = 0
        v.Background = [1.0, 1.0, 1.0]
        v.UseColorPaletteForBackground = 0

    if 'tooling' in names:
        tooling = ExtractBlock(Input=reader, Selectors=['/Root/tooling'])
        # full section: the (r, z) mesh and its mirror image about the axis r = 0
        section = Reflect(Input=tooling, Plane='X', Center=0.0, CopyInput=1)
        hoop = Calculator(Input=section, ResultArrayName='hoop_stress_MPa',
                          Function='hoop_stress/1e6')
        d = Show(hoop, overview)
        d.Representation = 'Surface'
        colour_by(d, overview, 'hoop_stress_MPa', 'POINTS', 'hoop stress [MPa]', 'Cool to Warm',
                  corner='Lower Left Corner')

    if 'particles' in names:
        particles = ExtractBlock(Input=reader, Selectors=['/Root/particles'])
        spheres = particle_glyphs(particles)
        for v, bar in ((overview, False), (closeup, True)):
            d = Show(spheres, v)
            colour_by(d, v, 'neck_ratio', 'POINTS', 'neck ratio a/rbar', 'Viridis (matplotlib)',
                      (0.0, 1.0))
            d.SetScalarBarVisibility(v, bar or 'tooling' not in names)

    label = Text(Text='%s\nt = %.1f min' % (os.path.basename(os.path.normpath(run_dir)),
                                            time / 60.0))
    t = Show(label, overview)
    t.Color = [0.0, 0.0, 0.0]
    t.FontSize = 14
    t.WindowLocation = 'Upper Left Corner'

    # cameras: both look along -Z at the (r, z) plane, press axis up
    for v in (overview, closeup):
        v.CameraPosition = [0.0, 0.0, 1.0]
        v.CameraFocalPoint = [0.0, 0.0, 0.0]
        v.CameraViewUp = [0.0, 1.0, 0.0]
        v.CameraParallelProjection = 1
        v.ResetCamera()
    if 'particles' in names:
        # close-up on the particle column
        info = spheres.GetDataInformation()
        b = info.GetBounds()
        closeup.CameraFocalPoint = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
        closeup.CameraPosition = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), b[5] + 10 * (b[3] - b[2])]
        closeup.CameraParallelScale = 0.55 * max(b[3] - b[2], b[1] - b[0])
    Render(overview)
    Render(closeup)
    SaveScreenshot(out_png, layout, ImageResolution=[1600, 900])
    print('snapshot.py: t = %g s -> %s' % (time, out_png))


if __name__ == '__main__':
    main(sys.argv)
