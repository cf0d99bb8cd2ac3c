// A Java agent that the spy test loads into hil-spy's JVM (JAVA_TOOL_OPTIONS=
// -javaagent:spy_probe.jar=FILE). Several times a second it writes what the
// windows show, read from Swing itself on the event thread, so that the test
// checks text and positions instead of guessing them from pixels:
//   window  TITLE  X  Y  WIDTH  HEIGHT            every visible window (screen)
//   row     X  Y  CELL...                         every JTable row as displayed, X Y
//                                                 the screen centre of its first cell
//   field   NAME  X  Y                            every field row lcm-spy's viewer
//                                                 drew last (click there to chart it)
// The file is replaced atomically, so a reader never sees half a dump.
import java.awt.Component;
import java.awt.Container;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Window;
import java.io.IOException;
import java.lang.reflect.Field;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.nio.file.StandardCopyOption;
import java.util.List;
import javax.swing.JFrame;
import javax.swing.JTable;
import javax.swing.SwingUtilities;

public final class SpyProbe {
  private SpyProbe() {}

  public static void premain(String file) {
    final Path out = Paths.get(file);
    final Path partial = Paths.get(file + ".partial");
    Thread thread = new Thread(() -> {
      while (true) {
        try {
          StringBuilder dump = new StringBuilder();
          SwingUtilities.invokeAndWait(() -> dumpWindows(dump));
          Files.write(partial, dump.toString().getBytes(StandardCharsets.UTF_8));
          Files.move(partial, out, StandardCopyOption.REPLACE_EXISTING,
                     StandardCopyOption.ATOMIC_MOVE);
          Thread.sleep(200);
        } catch (InterruptedException e) {
          return;
        } catch (IOException | RuntimeException | java.lang.reflect.InvocationTargetException e) {
          System.err.println("SpyProbe: " + e);
        }
      }
    }, "SpyProbe");
    thread.setDaemon(true);
    thread.start();
  }

  private static void dumpWindows(StringBuilder dump) {
    for (Window window : Window.getWindows()) {
      if (!window.isShowing()) continue;
      String title = window instanceof JFrame ? ((JFrame) window).getTitle() : "";
      Point p = window.getLocationOnScreen();
      dump.append("window\t").append(title).append('\t').append(p.x).append('\t').append(p.y)
          .append('\t').append(window.getWidth()).append('\t').append(window.getHeight())
          .append('\n');
      dumpComponents(window, dump);
    }
  }

  private static void dumpComponents(Container container, StringBuilder dump) {
    for (Component c : container.getComponents()) {
      if (!c.isShowing()) continue;
      if (c instanceof JTable) dumpTable((JTable) c, dump);
      if (c.getClass().getName().equals("lcm.spy.ObjectPanel")) dumpFields(c, dump);
      if (c instanceof Container) dumpComponents((Container) c, dump);
    }
  }

  private static void dumpTable(JTable table, StringBuilder dump) {
    Point origin = table.getLocationOnScreen();
    for (int row = 0; row < table.getRowCount(); ++row) {
      Rectangle cell = table.getCellRect(row, 0, true);
      dump.append("row\t").append(origin.x + (int) cell.getCenterX()).append('\t')
          .append(origin.y + (int) cell.getCenterY());
      for (int col = 0; col < table.getColumnCount(); ++col) {
        dump.append('\t').append(String.valueOf(table.getValueAt(row, col)).trim());
      }
      dump.append('\n');
    }
  }

  // lcm-spy keeps the rows it drew in ObjectPanel.visibleSparklines (name, ymin,
  // ymax, lastDrawNumber); a click between ymin and ymax opens that field's chart.
  private static void dumpFields(Component panel, StringBuilder dump) {
    try {
      int drawNumber = field(panel, "currentDrawNumber").getInt(panel);
      Rectangle visible = ((javax.swing.JComponent) panel).getVisibleRect();
      Point origin = panel.getLocationOnScreen();
      for (Object line : (List<?>) field(panel, "visibleSparklines").get(panel)) {
        if (field(line, "lastDrawNumber").getInt(line) != drawNumber) continue;
        int y = (field(line, "ymin").getInt(line) + field(line, "ymax").getInt(line)) / 2;
        if (y < visible.y || y >= visible.y + visible.height) continue;
        dump.append("field\t").append(field(line, "name").get(line)).append('\t')
            .append(origin.x + visible.x + visible.width / 2).append('\t').append(origin.y + y)
            .append('\n');
      }
    } catch (ReflectiveOperationException e) {
      dump.append("error\tObjectPanel: ").append(e).append('\n');
    }
  }

  private static Field field(Object o, String name) throws NoSuchFieldException {
    Field f = o.getClass().getDeclaredField(name);
    f.setAccessible(true);
    return f;
  }
}
